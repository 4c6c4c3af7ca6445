#pragma once
// The simulation the viewer shows: scene, model, state and workspace, plus the
// frame timing behind the stats line. No GL: tested without a window.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/scene.h"
#include "clothsim/stability.h"
#include "clothsim/step.h"
#include "clothsim_viewer/picking.h"
#include "clothsim_viewer/state_history.h"

namespace clothsim {

// Numbers of the stats line, averaged over the last completed window (about half a second).
struct FrameStats {
  double fps = 0;                  // displayed frames per wall second
  double sim_ms_per_frame = 0;     // wall ms spent stepping per simulated frame
  double realtime_factor = 0;      // simulated seconds per wall second
  StepProfile stage_ms_per_frame;  // ms per simulated frame in each step stage (steps = frames)
};

class SimSession {
 public:
  // Loads and builds `path`; throws clothsim::Error (SceneError, ParamError) on failure.
  SimSession(const std::filesystem::path& path, std::optional<std::uint64_t> seed, int threads);

  // Replaces the scene by `path`. On failure keeps the current scene and returns
  // the one-line error; returns an empty string on success.
  std::string try_load(const std::filesystem::path& path);

  // Switches the solver (clothsim::use_solver: the steps per frame follow it
  // where the scene file sets none) and restarts.
  void use_solver(Solver solver);

  // Back to the model's initial state (the parameters as edited are kept).
  void restart();
  // Runs params().simulation_steps steps. Returns false (and stops advancing)
  // once the cloth became unstable; instability() tells why. From a past
  // frame (after seek()) the later frames are dropped from the history first.
  bool advance_frame();

  // --- the history (state_history.h, docs/viewer.md) ---
  // The frames kept, newest last: every stable frame since the start, the
  // oldest dropped past the ring's capacity.
  const StateHistory& history() const { return history_; }
  // Puts back the exact state of simulated frame `frame` (pins and collider
  // drags included; a held mass is let go first). Returns false, changing
  // nothing, when the history does not hold it. The parameters as edited stay.
  bool seek(long frame);
  // The ring's capacity in frames for this cloth and the frames/s now.
  std::size_t history_capacity() const;

  // Call once per displayed frame, with the wall seconds since the last call.
  void count_displayed_frame(double wall_seconds);
  const FrameStats& stats() const { return stats_; }

  const ClothModel& model() const { return model_; }
  const ClothState& state() const { return state_; }
  const Colliders& colliders() const { return scene_.colliders; }
  const ShadingSpec& shading() const { return scene_.shading; }
  const Scene& scene() const { return scene_; }
  SimParams& params() { return scene_.params; }
  const SimParams& params() const { return scene_.params; }
  const std::filesystem::path& scene_path() const { return path_; }
  long simulated_frames() const { return simulated_frames_; }
  const Instability& instability() const { return instability_; }
  // How close the explicit step is to its limit with the parameters as they
  // are now (docs/stability.md). The costly part, the lattice's fastest mode,
  // is worked out again only when the scene or the enabled spring types change.
  StabilityEstimate stability();
  // --- the mouse, between frames (sim_session_input.cpp, docs/motion.md) ---
  // Pins or frees mass i; restart() and a new scene bring back the scene's pins.
  void set_pinned(int i, bool pin);
  // Holds mass i: pinned while held, and over each frame's steps moved in a
  // straight line from where it is to the target. release() lets it go (back
  // to its own pin state), moving as fast as it was pulled in the last frame.
  void grab(int i, const Vec3& target);
  void set_grab_target(const Vec3& target);
  void release();
  std::optional<int> grabbed() const { return grabbed_; }
  const Vec3& grab_target() const { return grab_target_; }
  // Moves a collider by `delta`: over the next frame, so friction feels the
  // drag's velocity, or at once (`at_once`, e.g. while paused).
  void move_collider(const ColliderRef& ref, const Vec3& delta, bool at_once);
  // Where the collider's centre is now (its motion applied).
  Vec3 collider_centre(const ColliderRef& ref) const;

  // Set when a new scene was loaded (the renderer rebuilds its buffers and the
  // camera reframes); cleared by the caller.
  bool scene_changed = true;

 private:
  void build(Scene scene, const std::filesystem::path& path);
  void hold_grabbed(int step, int steps);  // places the grabbed mass for step `step` of a frame
  Motion& motion_of(const ColliderRef& ref);
  void record_history();  // the frame just reached, as the newest entry

  std::optional<std::uint64_t> seed_;
  int threads_ = 0;
  std::filesystem::path path_;
  Scene scene_;
  ClothModel model_;
  ClothState state_;
  std::unique_ptr<StepWorkspace> workspace_;
  long simulated_frames_ = 0;
  Instability instability_;
  // the lattice's fastest mode per unit ks / m, for the spring types in the key; empty: stale
  std::optional<std::array<bool, spring_type_count>> fastest_mode_types_;
  double fastest_mode_ = 0;
  Colliders loaded_colliders_;  // as the scene placed them: restart() undoes the drags
  std::optional<int> grabbed_;
  bool grabbed_was_pinned_ = false;
  Vec3 grab_target_{0, 0, 0}, grab_from_{0, 0, 0};
  Vec3 grab_step_{0, 0, 0};  // m, how far the held mass moved per step in the last frame
  StateHistory history_;

  // the stats window being accumulated
  double window_wall_ = 0, window_step_wall_ = 0, window_sim_time_ = 0;
  long window_frames_ = 0, window_sim_frames_ = 0;
  FrameStats stats_;
};

}  // namespace clothsim
