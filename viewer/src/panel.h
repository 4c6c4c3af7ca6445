#pragma once
// The ImGui settings panel: live SimParams, appearance, scene picker, stats.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "clothsim/obj_sequence.h"
#include "clothsim_viewer/appearance.h"
#include "clothsim_viewer/capture.h"
#include "clothsim_viewer/sim_session.h"

namespace clothsim {

// What the user asked for in the panel this frame (the app carries it out).
struct PanelRequests {
  std::optional<std::filesystem::path> load;  // a scene picked from the list
  bool toggle_pause = false;
  bool step_one_frame = false;
  bool restart = false;
  bool toggle_obj_export = false;
  bool toggle_recording = false;
  std::optional<long> seek;      // a frame picked on the history slider
  std::optional<double> speed;   // simulated seconds per wall second
  std::optional<bool> lockstep;  // one simulated frame per displayed frame, or the wall clock
};

// How the simulation is played (the app owns the pacer).
struct PlaybackStatus {
  bool paused = false;
  bool lockstep = false;
  double speed = 1.0;
};

// What the capture section shows (the app owns the exporters).
struct CaptureStatus {
  const ObjSequence* obj_export = nullptr;  // null: not exporting
  const PngSequence* recording = nullptr;   // null: not recording
  std::filesystem::path ffmpeg;             // empty: not on PATH
  const VideoEncoder* video = nullptr;
  std::string error;                        // the last capture failure
};

class Panel {
 public:
  explicit Panel(std::filesystem::path scene_dir) : scene_dir_(std::move(scene_dir)) {}

  // The panel's width at content scale 1, in window pixels: narrow enough to
  // leave most of a 1024-wide window to the scene (docs/viewer.md).
  static constexpr float base_width = 290.0f;
  static constexpr float margin = 10.0f;  // between the panel and the window's edges, and the scene
  void set_scale(float scale) { scale_ = scale; }
  // Where the free part of the window begins: right of the panel and a margin.
  float right_edge() const { return scale_ * (margin + base_width + margin); }
  // Whether the panel was folded to its title bar in the last frame.
  bool collapsed() const { return collapsed_; }

  // Builds the panel for this ImGui frame, at the window's top left, base_width
  // wide; edits to the parameters go straight into session.params() once they
  // validate. The less used sections start closed.
  PanelRequests draw(SimSession& session, Appearance& appearance, const PlaybackStatus& playback,
                     const CaptureStatus& capture);

  // Shown in red under the scene picker until cleared (a failed load).
  void set_error(std::string message) { error_ = std::move(message); }

 private:
  void draw_scene_picker(const SimSession& session, PanelRequests& out);
  void draw_parameters(SimSession& session);
  void draw_wind(SimSession& session);
  // an invalid value is refused (shown in red) and the last valid parameters stay
  void apply_edit(SimSession& session, const SimParams& edited, bool changed);
  void draw_stability(SimSession& session);
  void draw_playback(const SimSession& session, const PlaybackStatus& playback, PanelRequests& out);
  void draw_history(const SimSession& session, const PlaybackStatus& playback, PanelRequests& out);
  void draw_stats(const SimSession& session);
  void draw_appearance(Appearance& appearance);
  void draw_capture(const CaptureStatus& capture, PanelRequests& out);

  std::filesystem::path scene_dir_;
  std::vector<std::filesystem::path> scenes_;
  std::string error_;
  std::string param_error_;
  float scale_ = 1.0f;
  bool collapsed_ = false;
};

// The *.json files of `dir`, sorted by name (empty when it cannot be read).
std::vector<std::filesystem::path> list_scene_files(const std::filesystem::path& dir);

}  // namespace clothsim
