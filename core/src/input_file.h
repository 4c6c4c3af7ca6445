#pragma once
// Reads a file the user named (a scene, an OBJ mesh) whole, refusing at once
// what could block or never end: a directory, a device, a FIFO, a socket, or a
// regular file over the size limit.
#include <cstdint>
#include <filesystem>
#include <string>

namespace clothsim {

struct InputFileKind {
  const char* a_name;    // "a scene file", in "is a directory, not a scene file"
  const char* the_name;  // "the file", in "cannot open the file"
};

// The file's bytes; SceneError(path, "", what is wrong) otherwise.
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes, InputFileKind kind);

}  // namespace clothsim
