#pragma once
// What a key press (typed or scripted) asks the viewer to do.
#include <cstdint>
#include <optional>
#include <string_view>

namespace clothsim {

enum class ViewerAction : std::uint8_t {
  toggle_pause,           // P
  step_one_frame,         // N (only while paused)
  restart,                // R
  quit,                   // ESC
  reset_camera,           // SPACE
  screenshot,             // S: PNG named by time, in the current directory
  mode_wireframe,         // 1
  mode_normals,           // 2
  mode_shaded,            // 3
  toggle_panel,           // H: hide or show the settings panel (clean screenshots)
  toggle_structural,      // script only: STRUCTURAL
  toggle_shearing,        // script only: SHEARING
  toggle_bending,         // script only: BENDING
  toggle_self_collision,  // script only: SELFCOLLISION
  print_state,            // script only: STATE prints one line about the cloth to stdout
  mode_textured,          // 4
  mode_bump,              // 5
  mode_displacement,      // 6
  mode_mirror,            // 7
  toggle_shadows,         // O: the shadow map on or off
  toggle_obj_export,      // E: start or stop the OBJ sequence export
  toggle_recording,       // V: start or stop recording PNG frames (and a video when ffmpeg is there)
  history_back,           // LEFT: one frame back in the history (only while paused)
  history_forward,        // RIGHT: one frame forward in the history (only while paused)
  slower,                 // -: half the playback speed (down to 1/8x)
  faster,                 // =: twice the playback speed (up to 4x)
  print_view,             // script only: VIEW prints the window and the free part the scene is framed in
};

// The script name of an action ("P", "ESC", "STRUCTURAL", ...).
std::string_view action_name(ViewerAction action);
// The action named `name` (case-insensitive; also "ESCAPE", "SPACE"), if any.
std::optional<ViewerAction> action_from_name(std::string_view name);

}  // namespace clothsim
