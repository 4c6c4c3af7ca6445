#include "data_paths.h"

#include <system_error>

#include "clothsim/errors.h"

#ifndef CLOTHSIM_INSTALLED_DATA_DIR
#define CLOTHSIM_INSTALLED_DATA_DIR "/usr/local/share/clothsim"
#endif

namespace clothsim {

std::filesystem::path data_directory() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path exe_dir = ec ? std::filesystem::path() : exe.parent_path();
  for (const std::filesystem::path& dir :
       {exe_dir, exe_dir / ".." / "share" / "clothsim", std::filesystem::path(CLOTHSIM_INSTALLED_DATA_DIR)}) {
    if (!dir.empty() && std::filesystem::is_directory(dir / "scene", ec)) return dir.lexically_normal();
  }
  throw Error("cannot find the scene/ directory next to " + exe.string() + " or in " +
              CLOTHSIM_INSTALLED_DATA_DIR);
}

std::filesystem::path default_scene_path() { return data_directory() / "scene" / "pinned2.json"; }

}  // namespace clothsim
