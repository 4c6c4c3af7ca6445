#pragma once
// Where the shipped scene/ and shaders/ live: next to the binary (build tree),
// or in the installed data directory. Never the current directory.
#include <filesystem>

namespace clothsim {

// The directory holding scene/ and shaders/; throws Error if none is found.
std::filesystem::path data_directory();
std::filesystem::path default_scene_path();  // data_directory() / "scene/pinned2.json"

}  // namespace clothsim
