#pragma once
// Writing files so that nothing already written is lost or left half-written.
#include <filesystem>
#include <string_view>

namespace clothsim {

// Writes `contents` to `path` + ".tmp", flushes, then renames it over `path`.
// On any failure the temporary is removed, `path` is untouched, and
// ExportError names the path and the system's reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// Creates `dir` (and parents) for an export. An existing non-empty directory
// is refused unless `force`; a path under a regular file fails with ExportError.
void prepare_output_directory(const std::filesystem::path& dir, bool force);

}  // namespace clothsim
