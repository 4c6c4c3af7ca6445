#include "panel.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <system_error>

#include "clothsim/errors.h"
#include "clothsim/self_collision_check.h"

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

// Where long messages wrap: unwrapped, the auto-sized panel grows to fit them.
float long_message_width() { return ImGui::GetFontSize() * 28.0f; }

}  // namespace

std::vector<std::filesystem::path> list_scene_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".json") out.push_back(it->path());
  std::sort(out.begin(), out.end());
  return out;
}

PanelRequests Panel::draw(SimSession& session, Appearance& appearance, bool paused, const CaptureStatus& capture) {
  PanelRequests out;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (!ImGui::Begin("Settings", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return out;
  }
  ImGui::PushItemWidth(150);

  draw_scene_picker(session, out);

  if (ImGui::Button(paused ? "Resume (P)" : "Pause (P)")) out.toggle_pause = true;
  ImGui::SameLine();
  ImGui::BeginDisabled(!paused);
  if (ImGui::Button("Step (N)")) out.step_one_frame = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Restart (R)")) out.restart = true;

  draw_parameters(session);

  draw_appearance(appearance);
  draw_capture(capture, out);
  draw_stats(session, paused);
  ImGui::PopItemWidth();
  ImGui::End();
  return out;
}

void Panel::draw_appearance(Appearance& appearance) {
  ImGui::Separator();
  ImGui::TextUnformatted("Appearance (docs/shading.md)");
  // one radio button per mode, labelled with its key (1..7), four on the first row
  int mode = static_cast<int>(appearance.mode);
  for (int k = 0; k < shading_mode_count; ++k) {
    std::string label(shading_mode_name(static_cast<ShadingMode>(k)));
    label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
    label += " (" + std::to_string(k + 1) + ")";
    if (k % 4 != 0) ImGui::SameLine();
    ImGui::RadioButton(label.c_str(), &mode, k);
  }
  appearance.mode = static_cast<ShadingMode>(mode);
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
  ImGui::Separator();
  ImGui::TextUnformatted("Capture (docs/capture.md)");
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
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 420.0f);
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
  ImGui::TextDisabled("or drop a scene .json onto the window; H hides this panel");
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

  ImGui::Separator();
  ImGui::TextUnformatted("Spring types");
  changed |= ImGui::Checkbox("Structural", &edited.enable_structural);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Shearing", &edited.enable_shearing);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Bending", &edited.enable_bending);

  ImGui::Separator();
  ImGui::TextUnformatted("Parameters");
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
  changed |= ImGui::InputDouble("Tear at (x rest, 0 off)", &edited.tear_stretch, 0.05, 0.5, "%.3f");
  // off / point (the assignment's) / robust (no vertex through a triangle): docs/self-collision.md
  int self_collision = static_cast<int>(edited.self_collision);
  if (ImGui::Combo("Self-collision", &self_collision, "off\0point\0robust\0")) {
    edited.self_collision = static_cast<SelfCollisionMode>(self_collision);
    changed = true;
  }
  // the scene's cloth with the point test that cannot hold it: said where the mode is chosen
  if (const std::string w = point_self_collision_warning(session.model(), edited); !w.empty())
    wrapped_text(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), w, long_message_width());

  ImGui::Separator();
  ImGui::TextUnformatted("Wind (docs/wind.md)");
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
  draw_stability(session);
}

void Panel::draw_stability(SimSession& session) {
  const StabilityEstimate e = session.stability();
  // amber from the advised margin: just under the limit the cloth is already near the edge (docs/stability.md)
  const ImVec4 colour = !e.stable()                         ? error_colour
                        : e.load() >= advised_stability_load ? ImVec4(1.0f, 0.75f, 0.3f, 1.0f)
                                                             : ImVec4(0.6f, 0.9f, 0.6f, 1.0f);
  ImGui::TextColored(colour, "Step stability: fastest mode at %.0f%% of the limit", 100.0 * e.load());
  if (!e.stable()) wrapped_text(colour, stability_warning(e, session.params()), long_message_width());
}

void Panel::draw_stats(const SimSession& session, bool paused) {
  const FrameStats& s = session.stats();
  const ClothModel& m = session.model();
  ImGui::Separator();
  ImGui::Text("%.1f fps, sim %.2f ms/frame, realtime x%.2f%s", s.fps, s.sim_ms_per_frame,
              s.realtime_factor, paused ? " (paused)" : "");
  // below 1 the simulation runs slower than real time: say so
  if (!paused && s.realtime_factor > 0 && s.realtime_factor < 0.95)
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "simulation slower than real time");
  ImGui::Text("%d masses, %zu springs", m.particle_count, m.spring_count());
  ImGui::Text("(%zu structural, %zu shearing, %zu bending)", m.spring_count(SpringType::structural),
              m.spring_count(SpringType::shearing), m.spring_count(SpringType::bending));
  if (session.state().torn_springs > 0) ImGui::Text("%d springs torn", session.state().torn_springs);
  const StepProfile& p = s.stage_ms_per_frame;
  if (p.integrate > 0.0)
    ImGui::Text("ms/frame: forces %.2f, integrate %.2f, self-coll. %.2f,", p.forces, p.integrate,
                p.self_collision);
  else  // one pass (step.h, StepProfile)
    ImGui::Text("ms/frame: forces + integrate %.2f, self-coll. %.2f,", p.forces, p.self_collision);
  ImGui::Text("          colliders %.2f, provot %.2f", p.colliders, p.provot);
  ImGui::Text("frame %ld, t = %.3f s", session.simulated_frames(), session.state().time);
  if (session.instability().unstable)
    wrapped_text(error_colour,
                 "unstable at step " + std::to_string(session.instability().step) + ": " +
                     session.instability().reason + " (press R)",
                 long_message_width());
}

}  // namespace clothsim
