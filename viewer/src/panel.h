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

  // Builds the panel for this ImGui frame; edits to the parameters go straight
  // into session.params() once they validate.
  PanelRequests draw(SimSession& session, Appearance& appearance, bool paused, const CaptureStatus& capture);

  // Shown in red under the scene picker until cleared (a failed load).
  void set_error(std::string message) { error_ = std::move(message); }

 private:
  void draw_scene_picker(const SimSession& session, PanelRequests& out);
  void draw_parameters(SimSession& session);
  void draw_stability(SimSession& session);
  void draw_stats(const SimSession& session, bool paused);
  void draw_appearance(Appearance& appearance);
  void draw_capture(const CaptureStatus& capture, PanelRequests& out);

  std::filesystem::path scene_dir_;
  std::vector<std::filesystem::path> scenes_;
  std::string error_;
  std::string param_error_;
};

// The *.json files of `dir`, sorted by name (empty when it cannot be read).
std::vector<std::filesystem::path> list_scene_files(const std::filesystem::path& dir);

}  // namespace clothsim
