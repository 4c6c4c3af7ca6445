#include "clothsim_viewer/sim_session.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "clothsim/errors.h"

namespace clothsim {
namespace {
constexpr double stats_window_seconds = 0.5;

// every collider's motion, in HistoryEntry::motions' order
template <class Fn>
void for_each_motion(Colliders& c, Fn fn) {
  for (auto& s : c.spheres) fn(s.motion);
  for (auto& s : c.planes) fn(s.motion);
  for (auto& s : c.boxes) fn(s.motion);
  for (auto& s : c.capsules) fn(s.motion);
  for (auto& s : c.meshes) fn(s.motion);
}
}  // namespace

SimSession::SimSession(const std::filesystem::path& path, std::optional<std::uint64_t> seed, int threads)
    : seed_(seed), threads_(threads) {
  Scene scene = load_scene(path);
  if (seed_) scene.cloth.seed = *seed_;
  build(std::move(scene), path);
}

void SimSession::build(Scene scene, const std::filesystem::path& path) {
  scene.params.validate();
  ClothModel model = build_cloth_model(scene.cloth);
  auto workspace = std::make_unique<StepWorkspace>(model, scene.params.solver);
  // nothing above threw: commit
  scene_ = std::move(scene);
  loaded_colliders_ = scene_.colliders;
  model_ = std::move(model);
  workspace_ = std::move(workspace);
  path_ = path;
  fastest_mode_types_.reset();
  scene_changed = true;
  restart();
}

std::string SimSession::try_load(const std::filesystem::path& path) {
  try {
    Scene scene = load_scene(path);
    if (seed_) scene.cloth.seed = *seed_;
    build(std::move(scene), path);
    return {};
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return path.string() + ": " + e.what();
  }
}

StabilityEstimate SimSession::stability() {
  const SimParams& p = scene_.params;
  const std::array<bool, spring_type_count> types{p.enable_structural, p.enable_shearing, p.enable_bending};
  if (fastest_mode_types_ != types) {
    fastest_mode_ = fastest_mode_per_stiffness(model_, p);
    fastest_mode_types_ = types;
  }
  return estimate_stability(model_, p, fastest_mode_);
}

void SimSession::use_solver(Solver solver) {
  clothsim::use_solver(scene_, solver);
  restart();
}

void SimSession::restart() {
  // the scene's pins and collider placement, and nothing held
  grabbed_.reset();
  for (int i = 0; i < model_.particle_count; ++i) model_.set_pinned(i, false);
  for (const auto& [x, y] : scene_.cloth.pinned) model_.set_pinned(model_.index(x, y), true);
  scene_.colliders = loaded_colliders_;
  state_ = model_.initial_state();
  simulated_frames_ = 0;
  instability_ = Instability{};
  workspace_->profile.reset();
  workspace_->carried.provot_corrections = 0;
  std::fill(workspace_->carried.bucket_touched_last_step.begin(), workspace_->carried.bucket_touched_last_step.end(), 0);
  history_.clear();
  record_history();
}

std::size_t SimSession::history_capacity() const {
  // every entry of one cloth has the same size: the newest stands for all
  const std::size_t entry = history_.empty() ? 0 : history_.at(history_.last_frame()).bytes();
  return StateHistory::capacity(entry, scene_.params.frames_per_sec);
}

void SimSession::record_history() {
  HistoryEntry& e = history_.push(simulated_frames_, history_capacity());
  e.state = state_;  // assigned into the recycled entry's arrays: no allocation once the ring is full
  e.pinned = model_.pinned;
  if (grabbed_) e.pinned[*grabbed_] = grabbed_was_pinned_ ? 1 : 0;  // held is not pinned
  e.motions.clear();
  for_each_motion(scene_.colliders, [&](const Motion& m) { e.motions.push_back(m); });
  e.carried = workspace_->carried;
}

bool SimSession::seek(long frame) {
  if (!history_.contains(frame)) return false;
  const HistoryEntry& e = history_.at(frame);
  grabbed_.reset();  // the mouse lets go: the entry's pins are the ones to keep
  state_ = e.state;
  for (int i = 0; i < model_.particle_count; ++i)
    if (model_.pinned[i] != e.pinned[i]) model_.set_pinned(i, e.pinned[i] != 0);
  std::size_t k = 0;
  for_each_motion(scene_.colliders, [&](Motion& m) { m = e.motions[k++]; });
  workspace_->carried = e.carried;
  simulated_frames_ = frame;
  instability_ = Instability{};  // only stable frames are recorded
  return true;
}

bool SimSession::advance_frame() {
  if (instability_.unstable) return false;
  history_.drop_after(simulated_frames_);  // resuming from a past frame: the later ones go
  const auto start = std::chrono::steady_clock::now();
  const int steps = scene_.params.simulation_steps;
  if (grabbed_) grab_from_ = state_.get(*grabbed_);
  for (int s = 0; s < steps; ++s) {
    if (grabbed_) hold_grabbed(s, steps);
    step(model_, scene_.colliders, scene_.params, state_, *workspace_, {.threads = threads_});
  }
  window_step_wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  window_sim_time_ += scene_.params.simulation_steps * scene_.params.dt();
  ++window_sim_frames_;
  ++simulated_frames_;
  instability_ = check_stability(model_, state_);
  if (instability_.unstable) return false;
  record_history();
  return true;
}

void SimSession::count_displayed_frame(double wall_seconds) {
  window_wall_ += wall_seconds;
  ++window_frames_;
  if (window_wall_ < stats_window_seconds) return;
  // close the window: rates over its wall time, stage times per simulated frame
  const double frames = window_sim_frames_ > 0 ? double(window_sim_frames_) : 1.0;
  const StepProfile& p = workspace_->profile;
  stats_.fps = window_frames_ / window_wall_;
  stats_.sim_ms_per_frame = 1e3 * window_step_wall_ / frames;
  stats_.realtime_factor = window_sim_time_ / window_wall_;
  stats_.stage_ms_per_frame.forces = 1e3 * p.forces / frames;
  stats_.stage_ms_per_frame.integrate = 1e3 * p.integrate / frames;
  stats_.stage_ms_per_frame.self_collision = 1e3 * p.self_collision / frames;
  stats_.stage_ms_per_frame.colliders = 1e3 * p.colliders / frames;
  stats_.stage_ms_per_frame.provot = 1e3 * p.provot / frames;
  stats_.stage_ms_per_frame.steps = window_sim_frames_;
  workspace_->profile.reset();
  window_wall_ = window_step_wall_ = window_sim_time_ = 0;
  window_frames_ = window_sim_frames_ = 0;
}

}  // namespace clothsim
