#include "panel.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

#include "clothsim/errors.h"
#include "clothsim/self_collision_check.h"
#include "clothsim_viewer/frame_pacer.h"

namespace clothsim {
namespace {

const ImVec4 error_colour(1.0f, 0.4f, 0.4f, 1.0f);

// A message in `colour`, wrapped at `wrap_x` (0: the panel's width).
void wrapped_text(const ImVec4& colour, const std::string& text, float wrap_x = 0.0f) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::PushTextWrapPos(wrap_x);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

}  // namespace

std::vector<std::filesystem::path> list_scene_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".json") out.push_back(it->path());
  std::sort(out.begin(), out.end());
  return out;
}

PanelRequests Panel::draw(SimSession& session, Appearance& appearance, const PlaybackStatus& playback,
                          const CaptureStatus& capture) {
  PanelRequests out;
  // pinned at the top left, its width fixed: the app frames the scene in the rest (right_edge())
  const float width = scale_ * base_width;
  ImGui::SetNextWindowPos(ImVec2(scale_ * margin, scale_ * margin), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0),
                                      ImVec2(width, ImGui::GetIO().DisplaySize.y - 2 * scale_ * margin));
  ImGui::SetNextWindowBgAlpha(0.85f);
  collapsed_ =
      !ImGui::Begin("Settings", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  if (collapsed_) {
    ImGui::End();
    return out;
  }
  // the widgets take what the labels on their right leave
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);

  draw_scene_picker(session, out);
  draw_playback(session, playback, out);
  draw_history(session, playback, out);

  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) draw_parameters(session);
  if (ImGui::CollapsingHeader("Wind")) draw_wind(session);
  if (ImGui::CollapsingHeader("Appearance")) draw_appearance(appearance);
  if (ImGui::CollapsingHeader("Capture")) draw_capture(capture, out);
  if (ImGui::CollapsingHeader("Statistics")) draw_stats(session);
  ImGui::PopItemWidth();
  ImGui::End();
  return out;
}

void Panel::draw_playback(const SimSession& session, const PlaybackStatus& playback, PanelRequests& out) {
  if (ImGui::Button(playback.paused ? "Resume (P)" : "Pause (P)")) out.toggle_pause = true;
  ImGui::SameLine();
  ImGui::BeginDisabled(!playback.paused);
  if (ImGui::Button("Step (N)")) out.step_one_frame = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Restart (R)")) out.restart = true;

  // speed: the listed factors (- and = step through them)
  ImGui::BeginDisabled(playback.lockstep);
  char current[32];
  std::snprintf(current, sizeof current, "%gx", playback.speed);
  if (ImGui::BeginCombo("Speed (- =)", current)) {
    for (double v : FramePacer::speeds) {
      char label[32];
      std::snprintf(label, sizeof label, "%gx", v);
      if (ImGui::Selectable(label, v == playback.speed)) out.speed = v;
    }
    ImGui::EndCombo();
  }
  ImGui::EndDisabled();
  bool lockstep = playback.lockstep;
  if (ImGui::Checkbox("One frame per display", &lockstep)) out.lockstep = lockstep;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the original's pacing: one simulated frame per displayed frame,\n"
        "so the speed follows the display's refresh rate");

  // how fast it really runs, against real time; amber when slower than asked
  const FrameStats& s = session.stats();
  ImGui::Text("%.0f fps, x%.2f of real time%s", s.fps, s.realtime_factor, playback.paused ? " (paused)" : "");
  if (!playback.paused && !playback.lockstep && s.realtime_factor > 0 &&
      s.realtime_factor < 0.95 * playback.speed)
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "slowed down: the machine cannot keep up");
  if (session.instability().unstable)
    wrapped_text(error_colour, "unstable at step " + std::to_string(session.instability().step) + ": " +
                                   session.instability().reason +
                                   " (press R, or pause and go back in the history)");
}

void Panel::draw_history(const SimSession& session, const PlaybackStatus& playback, PanelRequests& out) {
  const StateHistory& h = session.history();
  if (h.empty()) return;
  // the slider scrubs while paused; resuming from a past frame drops the later ones
  ImGui::BeginDisabled(!playback.paused);
  int frame = static_cast<int>(session.simulated_frames());
  char format[48];  // the slider prints the frame into it
  std::snprintf(format, sizeof format, "frame %%d, t = %.3f s", session.state().time);
  if (ImGui::SliderInt("History", &frame, static_cast<int>(h.first_frame()), static_cast<int>(h.last_frame()),
                       format))
    out.seek = frame;
  ImGui::EndDisabled();
  ImGui::TextDisabled(playback.paused ? "LEFT / RIGHT: a frame back / forward" : "pause (P) to scrub back");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "frames %ld .. %ld kept (%.1f MB); the ring keeps the last %.0f s or %zu MB, whichever is less",
        h.first_frame(), h.last_frame(), h.bytes() / 1e6, StateHistory::max_seconds,
        StateHistory::max_bytes >> 20);
}

void Panel::draw_appearance(Appearance& appearance) {
  // the modes in a list, each labelled with its key (1..7); docs/shading.md
  auto label = [](int k) {
    std::string name(shading_mode_name(static_cast<ShadingMode>(k)));
    name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    return name + " (" + std::to_string(k + 1) + ")";
  };
  const int mode = static_cast<int>(appearance.mode);
  if (ImGui::BeginCombo("Mode", label(mode).c_str())) {
    for (int k = 0; k < shading_mode_count; ++k)
      if (ImGui::Selectable(label(k).c_str(), k == mode)) appearance.mode = static_cast<ShadingMode>(k);
    ImGui::EndCombo();
  }
  ImGui::Checkbox("Shadows (O)", &appearance.shadows);
  // only the sliders the chosen mode uses, so the panel stays short
  const bool textured = appearance.mode == ShadingMode::textured || appearance.mode == ShadingMode::bump ||
                        appearance.mode == ShadingMode::displacement;
  const bool bumped = appearance.mode == ShadingMode::bump || appearance.mode == ShadingMode::displacement;
  if (textured) ImGui::SliderFloat("Texture repeat", &appearance.texture_repeat, 0.25f, 8.0f, "%.2f");
  if (bumped) ImGui::SliderFloat("Bump strength", &appearance.bump_strength, 0.0f, 4.0f, "%.2f");
  if (appearance.mode == ShadingMode::displacement)
    ImGui::SliderFloat("Displacement (m)", &appearance.displacement, 0.0f, 0.05f, "%.3f");
  ImGui::ColorEdit3("Cloth colour", appearance.cloth_color.data());
}

void Panel::draw_capture(const CaptureStatus& capture, PanelRequests& out) {
  // docs/capture.md
  ImGui::PushTextWrapPos(0.0f);
  if (ImGui::Button(capture.obj_export ? "Stop OBJ export (E)" : "Export OBJ (E)")) out.toggle_obj_export = true;
  ImGui::SameLine();
  if (ImGui::Button(capture.recording ? "Stop recording (V)" : "Record (V)")) out.toggle_recording = true;
  if (capture.obj_export)
    ImGui::Text("OBJ: %ld files in %s", capture.obj_export->files_written(), capture.obj_export->dir().c_str());
  if (capture.recording)
    ImGui::Text("PNG: %ld frames in %s", capture.recording->frames(), capture.recording->dir().c_str());
  if (capture.ffmpeg.empty())
    ImGui::TextDisabled("ffmpeg is not on PATH: recordings stay PNG frames");
  else
    ImGui::TextDisabled("a video is made with %s when recording stops", capture.ffmpeg.c_str());
  if (capture.video && capture.video->state() != VideoEncoder::State::idle) {
    const bool failed = capture.video->state() == VideoEncoder::State::failed;
    ImGui::TextColored(failed ? ImVec4(1.0f, 0.4f, 0.4f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s",
                       capture.video->message().c_str());
  }
  if (!capture.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", capture.error.c_str());
  ImGui::PopTextWrapPos();
}

void Panel::draw_scene_picker(const SimSession& session, PanelRequests& out) {
  const std::string current = session.scene_path().filename().string();
  if (ImGui::BeginCombo("Scene", current.c_str())) {
    // listed afresh each time it opens, so new files show up
    scenes_ = list_scene_files(scene_dir_);
    for (const auto& path : scenes_) {
      const bool selected = path.filename() == session.scene_path().filename();
      if (ImGui::Selectable(path.filename().string().c_str(), selected)) out.load = path;
    }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("or drop a .json here; H hides this panel");
  if (!error_.empty()) {
    wrapped_text(error_colour, "Could not load: " + error_);
    if (ImGui::SmallButton("Dismiss")) error_.clear();
  }
}

void Panel::draw_parameters(SimSession& session) {
  SimParams edited = session.params();
  bool changed = false;

  // verlet: the assignment's step; xpbd: small substeps for large cloth (docs/solvers.md)
  int solver = static_cast<int>(edited.solver);
  if (ImGui::Combo("Solver", &solver, "verlet\0xpbd\0")) {
    session.use_solver(static_cast<Solver>(solver));
    return;
  }

  changed |= ImGui::Checkbox("Structural", &edited.enable_structural);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Shearing", &edited.enable_shearing);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Bending", &edited.enable_bending);

  // the original shows density in g/cm^2: 1 kg/m^2 = 0.1 g/cm^2
  double density_g_cm2 = edited.density / 10.0;
  if (ImGui::InputDouble("Density (g/cm^2)", &density_g_cm2, 0.5, 5.0, "%.3f")) {
    edited.density = density_g_cm2 * 10.0;
    changed = true;
  }
  changed |= ImGui::InputDouble("ks (N/m)", &edited.ks, 100.0, 1000.0, "%.1f");
  changed |= ImGui::InputInt("Frames/s", &edited.frames_per_sec);
  changed |= ImGui::InputInt("Steps/frame", &edited.simulation_steps);
  const double damping_min = 0.0, damping_max = 1.0;
  changed |= ImGui::SliderScalar("Damping (%)", ImGuiDataType_Double, &edited.damping, &damping_min,
                                 &damping_max, "%.3f");
  double gravity[3] = {edited.gravity.x(), edited.gravity.y(), edited.gravity.z()};
  if (ImGui::InputScalarN("Gravity (m/s^2)", ImGuiDataType_Double, gravity, 3, nullptr, nullptr, "%.2f")) {
    edited.gravity = Vec3(gravity[0], gravity[1], gravity[2]);
    changed = true;
  }
  // 0 = never tears; springs already torn stay torn until restart (docs/tearing.md)
  changed |= ImGui::InputDouble("Tear at (x rest)", &edited.tear_stretch, 0.05, 0.5, "%.3f");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: never tears");
  // off / point (the assignment's) / robust (no vertex through a triangle): docs/self-collision.md
  int self_collision = static_cast<int>(edited.self_collision);
  if (ImGui::Combo("Self-collision", &self_collision, "off\0point\0robust\0")) {
    edited.self_collision = static_cast<SelfCollisionMode>(self_collision);
    changed = true;
  }
  // the scene's cloth with the point test that cannot hold it: said where the mode is chosen
  if (const std::string w = point_self_collision_warning(session.model(), edited); !w.empty())
    wrapped_text(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), w);

  apply_edit(session, edited, changed);
  draw_stability(session);
}

void Panel::draw_wind(SimSession& session) {
  SimParams edited = session.params();
  bool changed = false;
  // docs/wind.md
  // direction as an angle around the vertical axis and one above the horizon:
  // always a unit vector, so validate() never refuses it
  Wind& wind = edited.wind;
  const double rad_to_deg = 180.0 / 3.14159265358979323846;
  double heading = std::atan2(wind.direction.z(), wind.direction.x()) * rad_to_deg;
  double elevation = std::asin(std::clamp(wind.direction.y(), -1.0, 1.0)) * rad_to_deg;
  const double heading_min = -180.0, heading_max = 180.0, elevation_min = -90.0, elevation_max = 90.0;
  bool turned = ImGui::SliderScalar("Direction (deg)", ImGuiDataType_Double, &heading, &heading_min, &heading_max,
                                    "%.0f around y");
  turned |= ImGui::SliderScalar("Elevation (deg)", ImGuiDataType_Double, &elevation, &elevation_min,
                                &elevation_max, "%.0f");
  if (turned) {
    const double h = heading / rad_to_deg, e = elevation / rad_to_deg;
    wind.direction = Vec3(std::cos(e) * std::cos(h), std::sin(e), std::cos(e) * std::sin(h)).normalized();
    changed = true;
  }
  const double speed_min = 0.0, speed_max = 30.0, turbulence_min = 0.0, turbulence_max = 1.0;
  changed |= ImGui::SliderScalar("Wind speed (m/s)", ImGuiDataType_Double, &wind.speed, &speed_min, &speed_max,
                                 "%.1f");
  changed |= ImGui::SliderScalar("Turbulence", ImGuiDataType_Double, &wind.turbulence, &turbulence_min,
                                 &turbulence_max, "%.2f");

  apply_edit(session, edited, changed);
}

void Panel::apply_edit(SimSession& session, const SimParams& edited, bool changed) {
  if (changed) {
    // an invalid value is refused and the last valid parameters stay
    try {
      edited.validate();
      session.params() = edited;
      param_error_.clear();
    } catch (const Error& e) {
      param_error_ = e.what();
    }
  }
  if (!param_error_.empty()) {
    wrapped_text(error_colour, "Refused: " + param_error_);
  }
}

void Panel::draw_stability(SimSession& session) {
  if (session.params().solver == Solver::xpbd) {
    ImGui::TextDisabled("Stability: no limit (xpbd)");
    return;
  }
  const StabilityEstimate e = session.stability();
  // amber from the advised margin: just under the limit the cloth is already near the edge (docs/stability.md)
  const ImVec4 colour = !e.stable()                         ? error_colour
                        : e.load() >= advised_stability_load ? ImVec4(1.0f, 0.75f, 0.3f, 1.0f)
                                                             : ImVec4(0.6f, 0.9f, 0.6f, 1.0f);
  ImGui::TextColored(colour, "Stability: fastest mode at %.0f%% of limit", 100.0 * e.load());
  if (!e.stable()) wrapped_text(colour, stability_warning(e, session.params()));
}

void Panel::draw_stats(const SimSession& session) {
  const FrameStats& s = session.stats();
  const ClothModel& m = session.model();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::Text("sim %.2f ms per simulated frame", s.sim_ms_per_frame);
  ImGui::Text("%d masses, %zu springs (%zu structural, %zu shearing, %zu bending)", m.particle_count,
              m.spring_count(), m.spring_count(SpringType::structural), m.spring_count(SpringType::shearing),
              m.spring_count(SpringType::bending));
  if (session.state().torn_springs > 0) ImGui::Text("%d springs torn", session.state().torn_springs);
  const StepProfile& p = s.stage_ms_per_frame;
  if (p.integrate > 0.0)
    ImGui::Text("ms per frame: forces %.2f, integrate %.2f, self-collision %.2f, colliders %.2f, provot %.2f",
                p.forces, p.integrate, p.self_collision, p.colliders, p.provot);
  else  // one pass (step.h, StepProfile)
    ImGui::Text("ms per frame: forces + integrate %.2f, self-collision %.2f, colliders %.2f, provot %.2f",
                p.forces, p.self_collision, p.colliders, p.provot);
  ImGui::PopTextWrapPos();
}

}  // namespace clothsim
