// clothsim: the viewer by default, or the headless runner with --headless.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "clothsim/errors.h"
#include "clothsim/simd.h"
#include "data_paths.h"
#include "headless_runner.h"
#ifdef CLOTHSIM_HAS_VIEWER
#include "clothsim_viewer/viewer.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"clothsim: a real-time mass-spring cloth simulator.\n"
               "With no arguments it opens scene/pinned2.json in the viewer."};
  std::string scene_file;
  bool headless = false;
  clothsim::HeadlessOptions run;
  std::optional<long> frames;
  std::optional<double> seconds;
  std::optional<std::uint64_t> seed;
  std::string export_dir, summary_file, screenshot, keys, mouse, record_dir, pc2_file, mdd_file, solver;

  app.add_option("-f,--file", scene_file, "Scene JSON file to open (default: scene/pinned2.json)");
  app.add_flag("--headless", headless, "Simulate without a window and print a summary");
  app.add_option("--frames", frames, "Frames to simulate (headless), or to run before exiting (viewer)");
  app.add_option("--seconds", seconds, "Simulated seconds to run (headless; default 5)");
  app.add_option("--seed", seed, "Seed of the vertical cloth's random z offsets (overrides the scene)");
  app.add_option("--export-obj", export_dir,
                 "Directory for OBJ frames: frame_000000.obj, ... (headless, or the viewer from its start)");
  app.add_option("--export-pc2", pc2_file,
                 "PC2 point cache of the cloth's vertices (Blender's Mesh Cache; docs/capture.md)");
  app.add_option("--export-mdd", mdd_file, "MDD point cache of the cloth's vertices (Blender's Mesh Cache)");
  app.add_option("--every", run.export_every,
                 "Export every K-th frame (default 1): OBJ frames and cache samples");
  app.add_option("--summary", summary_file,
                 "Also write the summary as JSON to this file (the viewer: its pacing, written at exit)");
  app.add_flag("--force", run.force, "Allow writing into an existing, non-empty export directory");
  app.add_option("--solver", solver, "Solver: verlet (the assignment's) or xpbd (small steps); overrides the scene")
      ->check(CLI::IsMember({"verlet", "xpbd"}));
  app.add_option("--threads", run.threads, "Threads for the stepper (default: one below 20,000 masses, all cores above)");
  app.add_option("--screenshot", screenshot, "Viewer: save a PNG after --frames frames, then exit");
  app.add_option("--keys", keys,
                 "Viewer: scripted key presses 'FRAME:KEY,...' pressed at the start of displayed frame FRAME\n"
                 "(0-based), e.g. '5:P,6:N,9:R'. Keys: P pause, N one frame while paused, R restart,\n"
                 "S screenshot, 1..7 wireframe/normals/shaded/textured/bump/displacement/mirror, O shadows,\n"
                 "E OBJ export on/off, V recording on/off, H hide panel, SPACE reset camera, ESC quit;\n"
                 "script only: STRUCTURAL SHEARING BENDING SELFCOLLISION toggle, STATE prints a state line");
  app.add_option("--mouse", mouse,
                 "Viewer: scripted mouse 'FRAME:ACTION:X:Y,...' at the start of displayed frame FRAME, after\n"
                 "its --keys; X, Y window pixels. Actions: grab (shift + left press: the cloth vertex or\n"
                 "collider under X, Y), move (the cursor to X, Y), release (FRAME:release), pin (shift +\n"
                 "right click: pin or free the vertex under X, Y)");
  std::optional<double> quit_after;
  double speed = 1.0;
  bool lockstep = false;
  app.add_option("--quit-after", quit_after, "Viewer: exit (code 0) after this many wall-clock seconds");
  app.add_option("--speed", speed,
                 "Viewer: simulated seconds per wall second (default 1; the panel offers 1/8x to 4x)");
  app.add_flag(
      "--lockstep", lockstep,
      "Viewer: one simulated frame per displayed frame (the original's pacing; always so with --frames)");
  app.add_option("--record", record_dir, "Viewer: save every frame as PNG into this directory (and DIR/video.mp4 when ffmpeg is on PATH)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    clothsim::simd_target();  // a bad CLOTHSIM_SIMD stops here, before any work
    const std::filesystem::path scene =
        scene_file.empty() ? clothsim::default_scene_path() : std::filesystem::path(scene_file);
    if (!solver.empty()) run.solver = clothsim::solver_from_name(solver);
    if (headless) {
      run.scene_path = scene;
      run.frames = frames;
      run.seconds = seconds;
      run.seed = seed;
      run.export_dir = export_dir;
      run.pc2_path = pc2_file;
      run.mdd_path = mdd_file;
      run.summary_path = summary_file;
      run.progress_bar = isatty(STDERR_FILENO);
      return clothsim::run_headless(run, std::cout, std::cerr);
    }
#ifdef CLOTHSIM_HAS_VIEWER
    clothsim::ViewerOptions view;
    view.scene_path = scene;
    view.data_dir = clothsim::data_directory();
    view.frames = frames;
    view.seed = seed;
    view.screenshot_path = screenshot;
    view.keys = keys;
    view.mouse = mouse;
    view.record_dir = record_dir;
    view.export_dir = export_dir;
    view.export_every = run.export_every;
    view.pc2_path = pc2_file;
    view.mdd_path = mdd_file;
    view.force = run.force;
    view.threads = run.threads;
    view.solver = run.solver;
    view.quit_after = quit_after;
    view.summary_path = summary_file;
    view.speed = speed;
    view.lockstep = lockstep;
    return clothsim::run_viewer(view);
#else
    std::cerr << "clothsim: this build has no viewer; use --headless\n";
    return 2;
#endif
  } catch (const clothsim::Error& e) {
    std::cerr << "clothsim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "clothsim: unexpected error: " << e.what() << "\n";
    return 1;
  }
}
