#include "clothsim/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw ExportError("cannot write " + path.string() + ": " + what);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(path, std::strerror(errno));
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;  // a full disk often shows only here
  if (!written || !closed) {
    const int err = written ? errno : write_errno;
    std::remove(tmp.c_str());
    fail(path, std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    fail(path, ec.message());
  }
}

void prepare_output_directory(const std::filesystem::path& dir, bool force) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec)) fail(dir, "it exists and is not a directory");
    if (!std::filesystem::is_empty(dir, ec) && !force)
      fail(dir, "the directory exists and is not empty (use --force to write into it)");
    return;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(dir, ec.message());
}

}  // namespace clothsim
