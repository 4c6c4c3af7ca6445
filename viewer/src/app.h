#pragma once
// The viewer's main loop: input (typed and scripted), simulation, drawing,
// panel and screenshots, one displayed frame per iteration.
#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "browser_page.h"
#include "clothsim/obj_sequence.h"
#include "clothsim/point_cache.h"
#include "clothsim_viewer/appearance.h"
#include "clothsim_viewer/camera.h"
#include "clothsim_viewer/capture.h"
#include "clothsim_viewer/frame_pacer.h"
#include "clothsim_viewer/key_script.h"
#include "clothsim_viewer/mouse_script.h"
#include "clothsim_viewer/picking.h"
#include "clothsim_viewer/sim_session.h"
#include "clothsim_viewer/viewer.h"
#include "panel.h"
#include "renderer.h"
#include "window.h"

namespace clothsim {

class App {
 public:
  App(const ViewerOptions& options, std::vector<ScriptedKey> script, std::vector<ScriptedMouse> mouse,
      SimSession& session, Window& window);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // Runs until ESC, the window closes, options.frames frames were shown or
  // options.quit_after seconds passed. Returns the exit code.
  int run();

  // run()'s parts: what comes before the first frame (false: a capture could
  // not start, the exit code is 2), one displayed frame (false once the run
  // is over: the frame was not shown) and what ends the run (the exit code).
  // The browser calls next_frame() once per animation frame instead of the loop.
  bool begin_run();
  bool next_frame();
  int finish_run();

  // input from GLFW (the callbacks forward here)
  void on_key(int key, int action, int mods);
  void on_mouse_button(int button, int action, int mods);
  void on_cursor(double x, double y);
  void on_scroll(double dy);
  void on_drop(const std::filesystem::path& path);
  // a button press at window pixel (x, y), typed or scripted
  void press(int button, int mods, double x, double y);
  void release_button();

 private:
  void handle(ViewerAction action);
  void handle(const ScriptedMouse& event);
  // shift + left: grab the cloth vertex or the collider under the cursor; shift + right: pin / free a vertex
  bool start_grab(double x, double y);
  void toggle_pin(double x, double y);
  Ray ray_at(double x, double y) const;
  std::optional<int> vertex_at(const Ray& ray) const;
  Vec3 drag_plane_point(double x, double y) const;
  void load(const std::filesystem::path& path);
  void print_state() const;
  void print_view() const;
  // this displayed frame's simulated frames: one (paused N, --frames, lockstep) or as the wall clock calls
  // for
  void simulate(double wall_seconds, int& exit_code);
  bool advance_one(int& exit_code);  // one simulated frame, then the OBJ export; false once unstable
  void seek(long frame);             // to a frame of the history, while paused
  // the camera's view area: the window, less the panel when it is shown
  void update_view_area();
  ViewArea view_area() const;
  void apply_ui_scale(float scale);  // fonts and sizes for GLFW's content scale
  void write_summary(double wall_seconds) const;
  void draw_frame();
  bool save(const std::filesystem::path& path, bool announce);
  void show_new_scene();  // buffers, camera framing and the scene's shading
  // the camera to the start direction, framing the cloth where it is now, the colliders and the ground
  void frame_scene();
  void apply_scene_look();
  // capture (docs/capture.md): each reports to the terminal and the panel
  void start_obj_export(const std::filesystem::path& dir, long every, bool force);
  void stop_obj_export();
  // --export-pc2 / --export-mdd: false (and said why) when a cache fails
  bool start_point_caches();
  bool sample_point_caches();
  bool end_point_caches();
  void start_recording(const std::filesystem::path& dir);
  void stop_recording();
  void report_video();
  void report_capture_error(const std::string& message);
  CaptureStatus capture_status() const;
  PageStatus page_status() const;  // what the browser page shows (browser_page.h)

  const ViewerOptions& options_;
  KeyScript script_;
  SimSession& session_;
  Window& window_;
  std::optional<Renderer> renderer_;
  Panel panel_;
  OrbitCamera camera_;
  Appearance appearance_;

  std::optional<ObjSequence> obj_export_;
  std::vector<std::unique_ptr<PointCache>> point_caches_;
  std::optional<PngSequence> recording_;
  VideoEncoder video_;
  std::filesystem::path ffmpeg_;  // found on PATH at start; empty when absent
  VideoEncoder::State reported_video_state_ = VideoEncoder::State::idle;
  std::string capture_error_;

  std::deque<ViewerAction> pending_;  // typed keys, panel buttons, script presses
  std::optional<std::filesystem::path> pending_load_;
  FramePacer pacer_;
  bool lockstep_ = false;          // one simulated frame per displayed frame
  float ui_scale_ = 0;             // the content scale the fonts were made for
  long run_simulated_frames_ = 0;  // frames simulated since the window opened (restarts and scrubs included)
  double run_simulated_seconds_ = 0;
  bool paused_ = false;
  bool show_panel_ = true;
  bool step_requested_ = false;
  int screenshots_requested_ = 0;
  bool reported_instability_ = false;
  long frame_ = 0;  // displayed frames so far
  int exit_code_ = 0;
  std::chrono::steady_clock::time_point run_start_, last_frame_start_;

  enum class Drag { none, rotate, pan, vertex, collider };
  Drag drag_ = Drag::none;
  std::vector<ScriptedMouse> mouse_script_;
  std::size_t mouse_next_ = 0;
  // a vertex or collider drag follows the cursor on the plane through
  // drag_point_ facing the camera (its normal fixed at the press)
  Vec3 drag_point_{0, 0, 0}, drag_normal_{0, 0, 1};
  ColliderRef dragged_;
  double cursor_x_ = 0, cursor_y_ = 0;
};

}  // namespace clothsim
