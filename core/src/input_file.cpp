#include "input_file.h"

#include <fstream>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

std::string mebibytes(std::uintmax_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes, InputFileKind kind) {
  const std::string name = path.string();
  std::error_code ec;
  // stat, not open: opening a FIFO blocks until a writer comes, and a device
  // such as /dev/zero reads forever
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status))
    throw SceneError(name, "", std::string("is a directory, not ") + kind.a_name);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw SceneError(name, "",
                     std::string("is not a regular file (a device, FIFO or socket), not ") + kind.a_name);
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
      throw SceneError(name, "",
                       "is " + std::to_string(size) + " bytes, over the " + mebibytes(max_bytes) +
                           " limit for " + kind.a_name);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(name, "", std::string("cannot open ") + kind.the_name);
  // read at most one byte past the limit: a file that grows, or a regular file
  // whose size stat does not know (/proc), stops there too
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw SceneError(name, "", "is over the " + mebibytes(max_bytes) + " limit for " + kind.a_name);
  }
  if (in.bad()) throw SceneError(name, "", std::string("cannot read ") + kind.the_name);
  return text;
}

}  // namespace clothsim
