#include "app.h"

#include <GLFW/glfw3.h>
#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#endif
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <utility>

#include "browser_page.h"
#include "clothsim/atomic_file.h"
#include "clothsim/errors.h"
#include "clothsim_viewer/mesh_buffers.h"
#include "screenshot.h"

namespace clothsim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

App* app_of(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

void key_callback(GLFWwindow* w, int key, int, int action, int mods) { app_of(w)->on_key(key, action, mods); }
void mouse_button_callback(GLFWwindow* w, int button, int action, int mods) {
  app_of(w)->on_mouse_button(button, action, mods);
}
void cursor_callback(GLFWwindow* w, double x, double y) { app_of(w)->on_cursor(x, y); }
void scroll_callback(GLFWwindow* w, double, double dy) { app_of(w)->on_scroll(dy); }
void drop_callback(GLFWwindow* w, int count, const char** paths) {
  if (count > 0) app_of(w)->on_drop(paths[0]);  // one scene at a time: the first file
}

}  // namespace

App::App(const ViewerOptions& options, std::vector<ScriptedKey> script, std::vector<ScriptedMouse> mouse,
         SimSession& session, Window& window)
    : options_(options),
      script_(std::move(script)),
      session_(session),
      window_(window),
      panel_(options.data_dir / "scene"),
      lockstep_(options.lockstep || options.frames.has_value()),
      mouse_script_(std::move(mouse)) {
  pacer_.set_speed(options.speed);
  renderer_.emplace(options.data_dir / "shaders", options.data_dir / "textures");
  ffmpeg_ = find_ffmpeg();
  GLFWwindow* w = window_.handle();
  glfwSetWindowUserPointer(w, this);
  // ours first: ImGui's backend chains to them when it installs its own
  glfwSetKeyCallback(w, key_callback);
  glfwSetMouseButtonCallback(w, mouse_button_callback);
  glfwSetCursorPosCallback(w, cursor_callback);
  glfwSetScrollCallback(w, scroll_callback);
  glfwSetDropCallback(w, drop_callback);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's directory
  apply_ui_scale(window_.content_scale());
  ImGui_ImplGlfw_InitForOpenGL(w, true);
  ImGui_ImplOpenGL3_Init(imgui_glsl_version);
}

void App::apply_ui_scale(float scale) {
  // the default font drawn at its size times the scale, not magnified: sharp on a HiDPI screen
  if (scale == ui_scale_) return;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = std::round(13.0f * scale);
  io.Fonts->AddFontDefault(&font);
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(scale);
  if (ui_scale_ != 0) {  // the backend made the old font's texture: make it again
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  ui_scale_ = scale;
  panel_.set_scale(scale);
}

App::~App() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  renderer_.reset();  // GL objects go while the context is alive
}

void App::on_key(int key, int action, int) {
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
  const bool repeat = action == GLFW_REPEAT;
  switch (key) {
    case GLFW_KEY_P: if (!repeat) pending_.push_back(ViewerAction::toggle_pause); break;
    case GLFW_KEY_N: pending_.push_back(ViewerAction::step_one_frame); break;  // hold N to keep stepping
    case GLFW_KEY_R: if (!repeat) pending_.push_back(ViewerAction::restart); break;
#ifndef __EMSCRIPTEN__  // a page has nothing to quit to
    case GLFW_KEY_ESCAPE: pending_.push_back(ViewerAction::quit); break;
#endif
    case GLFW_KEY_SPACE: pending_.push_back(ViewerAction::reset_camera); break;
    case GLFW_KEY_S: if (!repeat) pending_.push_back(ViewerAction::screenshot); break;
    case GLFW_KEY_1: pending_.push_back(ViewerAction::mode_wireframe); break;
    case GLFW_KEY_2: pending_.push_back(ViewerAction::mode_normals); break;
    case GLFW_KEY_3: pending_.push_back(ViewerAction::mode_shaded); break;
    case GLFW_KEY_4: pending_.push_back(ViewerAction::mode_textured); break;
    case GLFW_KEY_5: pending_.push_back(ViewerAction::mode_bump); break;
    case GLFW_KEY_6: pending_.push_back(ViewerAction::mode_displacement); break;
    case GLFW_KEY_7: pending_.push_back(ViewerAction::mode_mirror); break;
    case GLFW_KEY_O: if (!repeat) pending_.push_back(ViewerAction::toggle_shadows); break;
    case GLFW_KEY_E: if (!repeat) pending_.push_back(ViewerAction::toggle_obj_export); break;
    case GLFW_KEY_V: if (!repeat) pending_.push_back(ViewerAction::toggle_recording); break;
    case GLFW_KEY_H: if (!repeat) pending_.push_back(ViewerAction::toggle_panel); break;
    case GLFW_KEY_LEFT:  // hold to keep going, as N
      pending_.push_back(ViewerAction::history_back);
      break;
    case GLFW_KEY_RIGHT:
      pending_.push_back(ViewerAction::history_forward);
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      if (!repeat) pending_.push_back(ViewerAction::slower);
      break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      if (!repeat) pending_.push_back(ViewerAction::faster);
      break;
    default: break;
  }
}

void App::on_mouse_button(int button, int action, int mods) {
  if (action == GLFW_RELEASE) {
    release_button();
    return;
  }
  // the panel keeps the mouse while it is over it
  if (ImGui::GetIO().WantCaptureMouse) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window_.handle(), &x, &y);
  press(button, mods, x, y);
}

void App::press(int button, int mods, double x, double y) {
  cursor_x_ = x;
  cursor_y_ = y;
  const bool shift = mods & GLFW_MOD_SHIFT;
  if (button == GLFW_MOUSE_BUTTON_LEFT && shift) {
    if (!start_grab(x, y)) drag_ = Drag::none;
  } else if (button == GLFW_MOUSE_BUTTON_RIGHT && shift) {
    toggle_pin(x, y);
    drag_ = Drag::none;
  } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
    drag_ = (mods & GLFW_MOD_CONTROL) ? Drag::pan : Drag::rotate;
  } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
    drag_ = Drag::pan;
  }
}

void App::release_button() {
  if (drag_ == Drag::vertex && session_.grabbed()) {
    const int i = *session_.grabbed();
    const Vec3 p = session_.state().get(i), t = session_.grab_target();
    std::printf("mouse: release vertex=%d position=%.9f,%.9f,%.9f target=%.9f,%.9f,%.9f\n", i, p.x(), p.y(), p.z(),
                t.x(), t.y(), t.z());
    session_.release();
  } else if (drag_ == Drag::collider) {
    const Vec3 c = session_.collider_centre(dragged_);
    std::printf("mouse: release collider=%s centre=%.9f,%.9f,%.9f\n", collider_name(dragged_).c_str(), c.x(),
                c.y(), c.z());
  }
  std::fflush(stdout);
  drag_ = Drag::none;
}

void App::on_cursor(double x, double y) {
  const double dx = x - cursor_x_, dy = y - cursor_y_;
  cursor_x_ = x;
  cursor_y_ = y;
  if (drag_ == Drag::none) return;
  int width = 0, height = 0;
  glfwGetWindowSize(window_.handle(), &width, &height);
  if (drag_ == Drag::rotate) {
    camera_.rotate_by_pixels(dx, dy, width, height);
  } else if (drag_ == Drag::pan) {
    camera_.pan_by_pixels(dx, dy, height);
  } else if (drag_ == Drag::vertex) {
    session_.set_grab_target(drag_plane_point(x, y));
  } else if (drag_ == Drag::collider) {
    // the point grabbed on the collider stays under the cursor; paused, it moves at once
    const Vec3 q = drag_plane_point(x, y);
    session_.move_collider(dragged_, q - drag_point_, paused_);
    drag_point_ = q;
  }
}

void App::on_scroll(double dy) {
  if (!ImGui::GetIO().WantCaptureMouse) camera_.zoom(dy);
}

void App::on_drop(const std::filesystem::path& path) { pending_load_ = path; }

void App::handle(const ScriptedMouse& event) {
  switch (event.action) {
    case MouseAction::grab: press(GLFW_MOUSE_BUTTON_LEFT, GLFW_MOD_SHIFT, event.x, event.y); break;
    case MouseAction::move: on_cursor(event.x, event.y); break;
    case MouseAction::release: release_button(); break;
    case MouseAction::pin: press(GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOD_SHIFT, event.x, event.y); break;
    case MouseAction::orbit:
      press(GLFW_MOUSE_BUTTON_LEFT, 0, event.x, event.y);
      break;
  }
}

void App::handle(ViewerAction action) {
  SimParams& params = session_.params();
  switch (action) {
    case ViewerAction::toggle_pause: paused_ = !paused_; break;
    case ViewerAction::step_one_frame: if (paused_) step_requested_ = true; break;
    case ViewerAction::restart:
      drag_ = Drag::none;  // restart lets go of what the mouse held
      session_.restart();
      pacer_.reset();
      reported_instability_ = false;
      break;
    case ViewerAction::quit: window_.request_close(); break;
    case ViewerAction::reset_camera:
      frame_scene();
      break;
    case ViewerAction::screenshot: ++screenshots_requested_; break;
    case ViewerAction::mode_wireframe: appearance_.mode = ShadingMode::wireframe; break;
    case ViewerAction::mode_normals: appearance_.mode = ShadingMode::normals; break;
    case ViewerAction::mode_shaded: appearance_.mode = ShadingMode::shaded; break;
    case ViewerAction::mode_textured: appearance_.mode = ShadingMode::textured; break;
    case ViewerAction::mode_bump: appearance_.mode = ShadingMode::bump; break;
    case ViewerAction::mode_displacement: appearance_.mode = ShadingMode::displacement; break;
    case ViewerAction::mode_mirror: appearance_.mode = ShadingMode::mirror; break;
    case ViewerAction::toggle_shadows: appearance_.shadows = !appearance_.shadows; break;
    case ViewerAction::toggle_obj_export:
      if (obj_export_)
        stop_obj_export();
      else
        start_obj_export(timestamped_name("clothsim-obj"), 1, false);
      break;
    case ViewerAction::toggle_recording:
      if (recording_)
        stop_recording();
      else
        start_recording(timestamped_name("clothsim-rec"));
      break;
    case ViewerAction::toggle_panel: show_panel_ = !show_panel_; break;
    case ViewerAction::toggle_structural: params.enable_structural = !params.enable_structural; break;
    case ViewerAction::toggle_shearing: params.enable_shearing = !params.enable_shearing; break;
    case ViewerAction::toggle_bending: params.enable_bending = !params.enable_bending; break;
    case ViewerAction::toggle_self_collision:
      params.self_collision =
          params.self_collision == SelfCollisionMode::off ? SelfCollisionMode::point : SelfCollisionMode::off;
      break;
    case ViewerAction::print_state: print_state(); break;
    case ViewerAction::history_back:
      seek(session_.simulated_frames() - 1);
      break;
    case ViewerAction::history_forward:
      seek(session_.simulated_frames() + 1);
      break;
    case ViewerAction::slower:
      pacer_.change_speed(-1);
      break;
    case ViewerAction::faster:
      pacer_.change_speed(+1);
      break;
    case ViewerAction::print_view:
      print_view();
      break;
  }
}

void App::seek(long frame) {
  // while paused only, as N; the frames after it stay until the simulation resumes
  if (!paused_ || frame == session_.simulated_frames() || !session_.history().contains(frame)) return;
  if (drag_ == Drag::vertex || drag_ == Drag::collider) drag_ = Drag::none;  // seek() lets go of them
  if (obj_export_) stop_obj_export();  // its files would no longer be one sequence
  session_.seek(frame);
  reported_instability_ = false;
}

void App::print_view() const {
  // one line a script can parse: the window and where the scene is framed in it (window pixels)
  const ViewArea& a = camera_.view_area();
  std::printf("view: frame=%ld window=%.0fx%.0f free_left=%.1f at_home=%d\n", frame_, a.width, a.height,
              a.left, camera_.at_home() ? 1 : 0);
  std::fflush(stdout);
}

ViewArea App::view_area() const {
  int width = 0, height = 0;
  window_.window_size(width, height);
  ViewArea a;
  a.width = std::max(width, 1);
  a.height = std::max(height, 1);
  // the panel's strip on the left, when it is shown and open (and leaves something free)
  if (show_panel_ && !panel_.collapsed()) a.left = std::min<double>(panel_.right_edge(), 0.5 * a.width);
  return a;
}

void App::update_view_area() { camera_.set_view_area(view_area()); }

void App::write_summary(double wall_seconds) const {
  nlohmann::json summary = {
      {"scene", session_.scene_path().string()},
      {"pacing", lockstep_ ? "lockstep" : "wall clock"},
      {"speed", pacer_.speed()},
      {"simulated_seconds", run_simulated_seconds_},
      {"wall_seconds", wall_seconds},
      {"displayed_frames", frame_},
      {"simulated_frames", run_simulated_frames_},
      {"realtime_factor", wall_seconds > 0 ? run_simulated_seconds_ / wall_seconds : 0.0},
      {"dropped_seconds", pacer_.dropped_seconds()},
  };
  write_file_atomically(options_.summary_path, summary.dump(2) + "\n");
}

void App::print_state() const {
  // one line a script can parse: the displayed frame, what was simulated, and a hash of the positions
  const ClothState& s = session_.state();
  std::printf("state: frame=%ld simulated_frames=%ld steps=%" PRIu64 " time=%.9f paused=%d hash=%016" PRIx64
              "\n",
              frame_, session_.simulated_frames(), s.step_count, s.time, paused_ ? 1 : 0, state_hash(s));
  std::fflush(stdout);
}

void App::load(const std::filesystem::path& path) {
  // a scene that fails keeps the current one; the panel shows why
  const std::string error = session_.try_load(path);
  if (error.empty()) {
    drag_ = Drag::none;
    panel_.set_error("");
    reported_instability_ = false;
    if (obj_export_) stop_obj_export();  // the files would mix two cloths
    end_point_caches();                  // the new cloth's vertex count may differ
    std::printf("clothsim: opened %s\n", path.string().c_str());
    std::fflush(stdout);
  } else {
    panel_.set_error(error);
    std::fprintf(stderr, "clothsim: %s\n", error.c_str());
  }
}

bool App::save(const std::filesystem::path& path, bool announce) {
  int width = 0, height = 0;
  window_.framebuffer_size(width, height);
  try {
    save_screenshot(path, width, height);
  } catch (const Error& e) {
    std::fprintf(stderr, "clothsim: %s\n", e.what());
    return false;
  }
  if (announce) {
    std::printf("clothsim: screenshot saved to %s\n", path.string().c_str());
    std::fflush(stdout);
  }
  return true;
}

void App::frame_scene() {
  const Aabb box = framing_box(session_.state(), session_.colliders());
  camera_.frame(box.lo, box.hi, cloth_size(session_.model()), view_area());
}

void App::show_new_scene() {
  renderer_->set_scene(session_.model(), session_.colliders(), session_.state());
  frame_scene();
  pacer_.reset();
  apply_scene_look();
  session_.scene_changed = false;
}

void App::apply_scene_look() {
  // the scene's shading key picks the mode and the albedo; a texture that cannot be
  // read leaves the shipped fabric and says why
  appearance_.apply(session_.shading());
  try {
    renderer_->use_albedo(session_.shading().texture);
  } catch (const Error& e) {
    renderer_->use_albedo({});
    panel_.set_error(std::string(e.what()) + "; showing the shipped fabric");
    std::fprintf(stderr, "clothsim: %s; showing the shipped fabric\n", e.what());
  }
}

void App::report_capture_error(const std::string& message) {
  capture_error_ = message;
  std::fprintf(stderr, "clothsim: %s\n", message.c_str());
}

void App::start_obj_export(const std::filesystem::path& dir, long every, bool force) {
  try {
    obj_export_.emplace(dir, every, force, session_.model(), session_.state());
    capture_error_.clear();
    std::printf("clothsim: exporting OBJ frames to %s (every %ld)\n", dir.c_str(), every);
    std::fflush(stdout);
  } catch (const Error& e) {
    obj_export_.reset();
    report_capture_error(e.what());
  }
}

void App::stop_obj_export() {
  std::printf("clothsim: OBJ export stopped: %ld files in %s\n", obj_export_->files_written(),
              obj_export_->dir().c_str());
  std::fflush(stdout);
  offer_downloads_in(obj_export_->dir());  // in the browser: the files as downloads
  obj_export_.reset();
}

bool App::start_point_caches() {
  try {
    for (const auto& [path, format] : {std::pair{options_.pc2_path, PointCacheFormat::pc2},
                                       std::pair{options_.mdd_path, PointCacheFormat::mdd}})
      if (!path.empty())
        point_caches_.push_back(std::make_unique<PointCache>(path, format, options_.export_every,
                                                             session_.model(), session_.state()));
  } catch (const Error& e) {
    point_caches_.clear();
    report_capture_error(e.what());
    return false;
  }
  return true;
}

bool App::sample_point_caches() {
  try {
    for (auto& cache : point_caches_) cache->after_frame(session_.state());
  } catch (const Error& e) {
    point_caches_.clear();  // the others end with it, leaving no files
    report_capture_error(e.what());
    return false;
  }
  return true;
}

bool App::end_point_caches() {
  bool ok = true;
  for (auto& cache : point_caches_) {
    try {
      cache->finish();
      std::printf("clothsim: %s cache saved: %ld samples in %s\n", point_cache_format_name(cache->format()),
                  cache->samples(), cache->path().c_str());
    } catch (const Error& e) {
      report_capture_error(e.what());
      ok = false;
    }
  }
  std::fflush(stdout);
  point_caches_.clear();
  return ok;
}

void App::start_recording(const std::filesystem::path& dir) {
  try {
    recording_.emplace(dir);
    capture_error_.clear();
    std::printf("clothsim: recording PNG frames to %s\n", dir.c_str());
    std::fflush(stdout);
  } catch (const Error& e) {
    recording_.reset();
    report_capture_error(e.what());
  }
}

void App::stop_recording() {
  const std::filesystem::path dir = recording_->dir();
  const long frames = recording_->frames();
  recording_.reset();
  std::printf("clothsim: recording stopped: %ld frames in %s\n", frames, dir.c_str());
  std::fflush(stdout);
  offer_downloads_in(dir);  // in the browser: the frames as downloads
  // the video is made in the background; report_video() tells when it is done
  if (frames > 0) video_.start(ffmpeg_, dir, session_.params().frames_per_sec);
  report_video();
}

void App::report_video() {
  // once per change: started, done, failed, or no ffmpeg
  video_.poll();
  if (video_.state() == reported_video_state_) return;
  reported_video_state_ = video_.state();
  std::FILE* out = video_.state() == VideoEncoder::State::failed ? stderr : stdout;
  std::fprintf(out, "clothsim: %s\n", video_.message().c_str());
  std::fflush(out);
}

CaptureStatus App::capture_status() const {
  CaptureStatus c;
  c.obj_export = obj_export_ ? &*obj_export_ : nullptr;
  c.recording = recording_ ? &*recording_ : nullptr;
  c.ffmpeg = ffmpeg_;
  c.video = &video_;
  c.error = capture_error_;
  return c;
}

void App::draw_frame() {
  int width = 0, height = 0;
  window_.framebuffer_size(width, height);
  renderer_->update_cloth(session_.model(), session_.state());
  renderer_->update_colliders(session_.colliders(), session_.state().time);
  renderer_->draw(camera_, session_.params(), appearance_, width, height);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  PlaybackStatus playback;
  playback.paused = paused_;
  playback.lockstep = lockstep_;
  playback.speed = pacer_.speed();
  const PanelRequests requests =
      show_panel_ ? panel_.draw(session_, appearance_, playback, capture_status()) : PanelRequests{};
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  // panel buttons act from the next frame on, like keys
  if (requests.toggle_pause) pending_.push_back(ViewerAction::toggle_pause);
  if (requests.step_one_frame) pending_.push_back(ViewerAction::step_one_frame);
  if (requests.restart) pending_.push_back(ViewerAction::restart);
  if (requests.load) pending_load_ = requests.load;
  if (requests.toggle_obj_export) pending_.push_back(ViewerAction::toggle_obj_export);
  if (requests.toggle_recording) pending_.push_back(ViewerAction::toggle_recording);
  if (requests.seek) seek(*requests.seek);
  if (requests.speed) pacer_.set_speed(*requests.speed);
  if (requests.lockstep && !options_.frames) {
    lockstep_ = *requests.lockstep;
    pacer_.reset();
  }
}

PageStatus App::page_status() const {
  PageStatus s;
  const FrameStats& stats = session_.stats();
  s.displayed_frames = frame_;
  s.simulated_seconds = run_simulated_seconds_;
  s.wall_seconds = seconds_between(run_start_, Clock::now());
  s.realtime_factor = stats.realtime_factor;
  const SimParams& p = session_.params();
  if (stats.sim_ms_per_frame > 0)
    s.step_capacity = p.simulation_steps * p.dt() / (1e-3 * stats.sim_ms_per_frame);
  s.fps = stats.fps;
  s.scene = session_.scene_path().filename().string();
  s.solver = solver_name(p.solver);
  return s;
}

bool App::advance_one(int& exit_code) {
  if (!session_.advance_frame()) {
    if (!reported_instability_) {
      const Instability& u = session_.instability();
      std::fprintf(stderr, "clothsim: the simulation became unstable at step %" PRIu64 ": %s (press R)\n",
                   u.step, u.reason.c_str());
      reported_instability_ = true;
    }
    return false;
  }
  ++run_simulated_frames_;
  run_simulated_seconds_ += session_.params().simulation_steps * session_.params().dt();
  if (obj_export_) {
    try {
      obj_export_->after_frame(session_.model(), session_.state());
    } catch (const Error& e) {
      report_capture_error(e.what());
      stop_obj_export();
      exit_code = 2;
    }
  }
  if (!point_caches_.empty() && !sample_point_caches()) exit_code = 2;
  return true;
}

void App::simulate(double wall_seconds, int& exit_code) {
  if (paused_ && !step_requested_) {
    pacer_.reset();  // a pause is not made up for
    return;
  }
  // N while paused, --frames and lockstep pacing: one frame
  if (paused_ || lockstep_) {
    advance_one(exit_code);
    return;
  }
  const SimParams& p = session_.params();
  const double frame_seconds = p.simulation_steps * p.dt();
  pacer_.start_display_frame(wall_seconds);
  const auto start = Clock::now();
  while (pacer_.frame_due(frame_seconds, seconds_between(start, Clock::now())) && advance_one(exit_code))
    pacer_.frame_simulated(frame_seconds);
  pacer_.end_display_frame(frame_seconds, seconds_between(start, Clock::now()));
}

int App::run() {
  if (!begin_run()) return 2;
#ifdef __EMSCRIPTEN__
  // the browser owns the loop: one frame per animation frame, after run() returned
  emscripten_set_main_loop_arg(
      [](void* app) {
        App& a = *static_cast<App*>(app);
        if (a.next_frame()) return;
        a.finish_run();
        emscripten_cancel_main_loop();
      },
      this, 0, false);
  return 0;
#else
  while (next_frame()) {
  }
  return finish_run();
#endif
}

bool App::begin_run() {
  if (!options_.record_dir.empty()) {
    start_recording(options_.record_dir);
    if (!recording_) return false;
  }
  if (!options_.export_dir.empty()) {
    start_obj_export(options_.export_dir, options_.export_every, options_.force);
    if (!obj_export_) return false;
  }
  if (!start_point_caches()) return false;
  // the first scene before any key: a scripted "0:4" overrides the scene's mode
  show_new_scene();
  run_start_ = last_frame_start_ = Clock::now();
  frame_ = 0;
  return true;
}

bool App::next_frame() {
  const bool scripted = options_.frames.has_value();
  // --frames 0 still shows (and can save) one frame, without simulating it
  const long total = scripted ? std::max(*options_.frames, 1L) : -1;
  const bool simulate_any = !scripted || *options_.frames > 0;
  if (window_.should_close() || (scripted && frame_ >= total)) return false;
  const auto now = Clock::now();
  const double since_last = seconds_between(last_frame_start_, now);
  if (frame_ > 0) session_.count_displayed_frame(since_last);
  last_frame_start_ = now;
  if (options_.quit_after && seconds_between(run_start_, now) >= *options_.quit_after) return false;

  // input: typed keys and drops, then this frame's scripted presses
  glfwPollEvents();
  apply_ui_scale(window_.content_scale());  // the window moved to a screen of another scale
  for (ViewerAction a : script_.take(frame_)) pending_.push_back(a);
  while (!pending_.empty()) {
    const ViewerAction a = pending_.front();
    pending_.pop_front();
    handle(a);
  }
  for (; mouse_next_ < mouse_script_.size() && mouse_script_[mouse_next_].frame <= frame_; ++mouse_next_)
    handle(mouse_script_[mouse_next_]);
  if (window_.should_close()) return false;
  if (pending_load_) {
    load(*pending_load_);
    pending_load_.reset();
  }
  if (session_.scene_changed) show_new_scene();
  update_view_area();  // a resize, the panel shown or hidden: reframed if the camera was not moved

  if (simulate_any) simulate(since_last, exit_code_);
  step_requested_ = false;

  draw_frame();
  for (; screenshots_requested_ > 0; --screenshots_requested_) {
    const std::filesystem::path path = timestamped_screenshot_path(".");
    if (save(path, true)) offer_download(path);
  }
  if (recording_ && !save(recording_->next(), false)) {
    stop_recording();  // save() said why; one message, not one a frame
    exit_code_ = 2;
  }
  report_video();
  if (scripted && frame_ + 1 == total && !options_.screenshot_path.empty())
    if (!save(options_.screenshot_path, true)) exit_code_ = 2;
  publish_page_status(page_status());
  glfwSwapBuffers(window_.handle());
  ++frame_;
  return true;
}

int App::finish_run() {
  const bool scripted = options_.frames.has_value();
  int exit_code = exit_code_;
  const double wall = seconds_between(run_start_, Clock::now());
  // what was still being captured ends with the run; a scripted run waits for its video
  if (obj_export_) stop_obj_export();
  if (!end_point_caches()) exit_code = 2;
  if (recording_) stop_recording();
  if (video_.state() == VideoEncoder::State::running) {
    video_.wait();
    report_video();
  }
  if (scripted && video_.state() == VideoEncoder::State::failed) exit_code = 2;
  if (mouse_next_ < mouse_script_.size())
    std::fprintf(stderr, "clothsim: %zu --mouse events were after the last frame and not used\n",
                 mouse_script_.size() - mouse_next_);
  if (script_.remaining() > 0)
    std::fprintf(stderr, "clothsim: %zu --keys presses were after the last frame and not used\n",
                 script_.remaining());
  if (!options_.summary_path.empty()) {
    try {
      write_summary(wall);
    } catch (const Error& e) {
      std::fprintf(stderr, "clothsim: %s\n", e.what());
      exit_code = 2;
    }
  }
  return exit_code;
}

}  // namespace clothsim
