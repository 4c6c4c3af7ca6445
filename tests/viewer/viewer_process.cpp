#include "viewer_process.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {
std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

bool xvfb_available() { return std::string(CLOTHSIM_XVFB_RUN).find("NOTFOUND") == std::string::npos; }

std::string scene_path(const std::string& name) {
  return std::string(CLOTHSIM_SCENE_DIR) + "/" + name + ".json";
}

ViewerProcess run_viewer_process(const std::string& args, bool with_display) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  ViewerProcess r;
  r.dir = fs::path(CLOTHSIM_TEST_OUT_DIR) / name;
  fs::remove_all(r.dir);
  fs::create_directories(r.dir);
  std::string cmd = "cd '" + r.dir.string() + "' && ";
  if (with_display)
    cmd += "LIBGL_ALWAYS_SOFTWARE=1 '" + std::string(CLOTHSIM_XVFB_RUN) + "' -a -s '-screen 0 1280x1024x24' ";
  else
    cmd += "env -u DISPLAY -u WAYLAND_DISPLAY ";
  // one stepper thread: OpenMP's spinning threads and llvmpipe's would share the same cores
  cmd += "'" + std::string(CLOTHSIM_BINARY) + "' --threads 1 " + args + " > stdout.txt 2> stderr.txt";
  const int status = std::system(cmd.c_str());
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(r.dir / "stdout.txt");
  r.err = read_text(r.dir / "stderr.txt");
  return r;
}
