#pragma once
// The interactive viewer: a GLFW window with an OpenGL 3.3 renderer and an
// ImGui settings panel over the core library. See docs/viewer.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "clothsim/sim_params.h"

namespace clothsim {

struct ViewerOptions {
  std::filesystem::path scene_path;  // scene opened first
  std::filesystem::path data_dir;    // holds scene/ (the picker), shaders/ and textures/
  std::optional<long> frames;        // run this many frames (one simulated frame each), then exit 0
  std::optional<double> quit_after;  // s, wall clock: exit 0 after this long
  std::string summary_path;  // JSON written at exit: simulated and wall seconds, frames, realtime factor
  double speed = 1.0;        // simulated seconds per wall second (wall-clock pacing)
  bool lockstep = false;     // one simulated frame per displayed frame (the original's pacing)
  std::optional<std::uint64_t> seed; // overrides the scene's seed
  std::string screenshot_path;       // PNG saved after the last frame (needs frames)
  std::string keys;                  // scripted key presses "FRAME:KEY,..." (key_script.h)
  std::string mouse;                 // scripted mouse "FRAME:ACTION:X:Y,..." (mouse_script.h)
  std::string record_dir;            // every frame saved as PNG into this directory (a video at the end with ffmpeg)
  std::string export_dir;            // OBJ sequence export from the start (obj_sequence.h)
  std::string pc2_path, mdd_path;    // point caches from the start (point_cache.h), ended with the run
  long export_every = 1;             // every K-th simulated frame (OBJ frames and cache samples)
  bool force = false;                // export into a non-empty directory
  int threads = 0;                   // stepper threads; 0 = the stepper's choice (StepOptions::threads)
  std::optional<Solver> solver;      // overrides the first scene's "solver"
};

// Opens the window and runs until ESC, closing the window, or `frames`. In the
// browser build it returns once the page's main loop is set up, which goes on
// using `options`: they must outlive the call there.
// Returns the process exit code: 0 on success, 2 when no window can be opened
// (no display) or an option is invalid. Throws clothsim::Error on a scene that
// fails to load at start.
int run_viewer(const ViewerOptions& options);

}  // namespace clothsim
