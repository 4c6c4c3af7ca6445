#pragma once
// The simulation the viewer shows: scene, model, state and workspace, plus the
// frame timing behind the stats line. No GL: tested without a window.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"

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

  // Back to the model's initial state (the parameters as edited are kept).
  void restart();
  // Runs params().simulation_steps steps. Returns false (and stops advancing)
  // once the cloth became unstable; instability() tells why.
  bool advance_frame();

  // Call once per displayed frame, with the wall seconds since the last call.
  void count_displayed_frame(double wall_seconds);
  const FrameStats& stats() const { return stats_; }

  const ClothModel& model() const { return model_; }
  const ClothState& state() const { return state_; }
  const Colliders& colliders() const { return scene_.colliders; }
  const ShadingSpec& shading() const { return scene_.shading; }
  SimParams& params() { return scene_.params; }
  const SimParams& params() const { return scene_.params; }
  const std::filesystem::path& scene_path() const { return path_; }
  long simulated_frames() const { return simulated_frames_; }
  const Instability& instability() const { return instability_; }
  // Set when a new scene was loaded (the renderer rebuilds its buffers and the
  // camera reframes); cleared by the caller.
  bool scene_changed = true;

 private:
  void build(Scene scene, const std::filesystem::path& path);

  std::optional<std::uint64_t> seed_;
  int threads_ = 0;
  std::filesystem::path path_;
  Scene scene_;
  ClothModel model_;
  ClothState state_;
  std::unique_ptr<StepWorkspace> workspace_;
  long simulated_frames_ = 0;
  Instability instability_;

  // the stats window being accumulated
  double window_wall_ = 0, window_step_wall_ = 0, window_sim_time_ = 0;
  long window_frames_ = 0, window_sim_frames_ = 0;
  FrameStats stats_;
};

}  // namespace clothsim
