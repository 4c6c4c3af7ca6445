// run_viewer: checks the options, loads the scene, opens the window, runs the app.
#include "clothsim_viewer/viewer.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "app.h"
#include "clothsim/errors.h"
#include "clothsim_viewer/key_script.h"
#include "clothsim_viewer/mouse_script.h"
#include "clothsim_viewer/sim_session.h"
#include "window.h"

namespace clothsim {

int run_viewer(const ViewerOptions& options) {
  if (options.frames && *options.frames < 0) throw Error("--frames must be >= 0");
  if (!options.screenshot_path.empty() && !options.frames)
    throw Error("--screenshot needs --frames N (the frame after which it is saved); press S in the window instead");
  if (options.export_every < 1) throw Error("--every must be >= 1");
  if (options.quit_after && !(*options.quit_after > 0 && std::isfinite(*options.quit_after)))
    throw Error("--quit-after must be a number of seconds > 0");
  if (!(options.speed > 0 && std::isfinite(options.speed))) throw Error("--speed must be a number > 0");
  std::vector<ScriptedKey> script = parse_key_script(options.keys);
  std::vector<ScriptedMouse> mouse = parse_mouse_script(options.mouse);

  // the scene first: its errors do not need a display
  auto session = std::make_unique<SimSession>(options.scene_path, options.seed, options.threads);
  if (options.solver) session->use_solver(*options.solver);

  std::string error;
  const bool scripted = options.frames.has_value();
  std::unique_ptr<Window> window = Window::open(1024, 800, "Cloth Simulator", !scripted, error);
  if (!window) {
    std::fprintf(stderr, "clothsim: %s; use --headless to simulate without a window\n", error.c_str());
    return 2;
  }
  auto app = std::make_unique<App>(options, std::move(script), std::move(mouse), *session, *window);
  const int code = app->run();
#ifdef __EMSCRIPTEN__
  // in the page run() returns at once and the browser calls the frames: what
  // they use lives as long as the page
  app.release();
  window.release();
  session.release();
#endif
  return code;
}

}  // namespace clothsim
