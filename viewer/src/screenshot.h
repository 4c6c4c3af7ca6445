#pragma once
// PNG screenshots of the framebuffer being drawn.
#include <filesystem>
#include <string>

namespace clothsim {

// Reads the back buffer (call before swapping) and writes it as an RGB PNG,
// top row first. Throws ExportError when the file cannot be written.
void save_screenshot(const std::filesystem::path& path, int framebuffer_width, int framebuffer_height);

// "clothsim-YYYYMMDD-HHMMSS-mmm.png" in `dir` for the current local time, with
// "-2", "-3"... appended when that file already exists.
std::filesystem::path timestamped_screenshot_path(const std::filesystem::path& dir);
// "PREFIX-YYYYMMDD-HHMMSS-mmm" for the current local time (the panel's capture directories).
std::string timestamped_name(const std::string& prefix);

}  // namespace clothsim
