#pragma once
// Runs the clothsim binary as a child process, as a user would, and captures
// its exit status, stdout and stderr (for the reliability tests).
#include <filesystem>
#include <string>
#include <vector>

namespace clothsim::test {

struct ProcessResult {
  int exit_code = -1;  // the exit status, or 128 + signal when killed by a signal
  bool signalled = false;
  std::string out, err;
};

// Runs `program args...` with stdout and stderr sent to files in `work_dir`.
ProcessResult run_process(const std::filesystem::path& program, const std::vector<std::string>& args,
                          const std::filesystem::path& work_dir);

// The clothsim binary under test (CLOTHSIM_BINARY, set by CMake).
std::filesystem::path clothsim_binary();

// A fresh, empty directory under the system temporary directory.
std::filesystem::path fresh_temp_dir(const std::string& name);

std::string read_text(const std::filesystem::path& path);
void write_text(const std::filesystem::path& path, const std::string& text);

// True if `text` holds "nan" or "inf" as a number anywhere (case-insensitive).
bool has_non_finite_token(const std::string& text);

}  // namespace clothsim::test
