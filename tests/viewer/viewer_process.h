#pragma once
// Runs the clothsim binary under xvfb-run (Mesa's software OpenGL, one
// stepper thread) in a fresh directory named after the current test, and
// collects what it printed.
#include <filesystem>
#include <string>

struct ViewerProcess {
  int rc = -1;
  std::string out, err;
  std::filesystem::path dir;
  std::string describe() const { return "stdout:\n" + out + "\nstderr:\n" + err; }
};

// `with_display` false runs it with no display at all (errors found before a window opens).
ViewerProcess run_viewer_process(const std::string& args, bool with_display = true);
bool xvfb_available();
std::string scene_path(const std::string& name);  // a shipped scene, by name without .json
