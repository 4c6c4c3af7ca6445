#include "headless_runner.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "clothsim/atomic_file.h"
#include "clothsim/cloth_metrics.h"
#include "clothsim/crossings.h"
#include "clothsim/errors.h"
#include "clothsim/obj_sequence.h"
#include "clothsim/point_cache.h"
#include "clothsim/scene.h"
#include "clothsim/self_collision_check.h"
#include "clothsim/simd.h"
#include "clothsim/stability.h"
#include "clothsim/step.h"
#include "clothsim/tearing.h"

namespace clothsim {
namespace {

using Clock = std::chrono::steady_clock;

long frames_to_run(const HeadlessOptions& o, const SimParams& params) {
  if (o.frames && o.seconds) throw Error("give --frames or --seconds, not both");
  if (o.frames) {
    if (*o.frames < 0) throw Error("--frames must be >= 0");
    return *o.frames;
  }
  const double seconds = o.seconds.value_or(5.0);
  if (!(seconds >= 0) || !std::isfinite(seconds)) throw Error("--seconds must be a finite number >= 0");
  return std::lround(std::ceil(seconds * params.frames_per_sec - 1e-9));
}

// A bar redrawn in place on a terminal; otherwise a plain line every few seconds.
class Progress {
 public:
  Progress(std::ostream& out, bool bar, long total) : out_(out), bar_(bar), total_(total) {}
  void update(long frame, double rtf) {
    const auto now = Clock::now();
    if (now - last_ < (bar_ ? std::chrono::milliseconds(100) : std::chrono::seconds(3)) && frame < total_) return;
    last_ = now;
    const int percent = total_ ? static_cast<int>(100 * frame / total_) : 100;
    char rtf_text[32];
    std::snprintf(rtf_text, sizeof rtf_text, "%.2f", rtf);
    if (bar_) {
      const int width = 30, filled = percent * width / 100;
      out_ << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << percent
           << "% frame " << frame << "/" << total_ << "  realtime x" << rtf_text << std::flush;
      if (frame >= total_) out_ << "\n";
    } else {
      out_ << "progress: frame " << frame << "/" << total_ << " (" << percent << "%), realtime x" << rtf_text
           << std::endl;
    }
  }

 private:
  std::ostream& out_;
  bool bar_;
  long total_;
  Clock::time_point last_{};
};

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

int run_headless(const HeadlessOptions& o, std::ostream& out, std::ostream& progress_out) {
  Scene scene = load_scene(o.scene_path);
  if (o.seed) scene.cloth.seed = *o.seed;
  if (o.solver) use_solver(scene, *o.solver);
  if (o.export_every < 1) throw Error("--every must be >= 1");
  const long total_frames = frames_to_run(o, scene.params);
  const ClothModel model = build_cloth_model(scene.cloth);
  // said before stepping: past the limit the run goes on, jittering, held by Provot
  const std::string warning = stability_warning(estimate_stability(model, scene.params), scene.params);
  if (!warning.empty()) progress_out << "clothsim: warning: " << o.scene_path.string() << ": " << warning << "\n";
  const std::string self_collision_warning = point_self_collision_warning(model, scene.params);
  if (!self_collision_warning.empty())
    progress_out << "clothsim: warning: " << o.scene_path.string() << ": " << self_collision_warning << "\n";
  ClothState state = model.initial_state();
  auto ws = std::make_unique<StepWorkspace>(model, scene.params.solver);
  const StepOptions options{.threads = o.threads};
  std::optional<ObjSequence> exporter;
  if (!o.export_dir.empty()) exporter.emplace(o.export_dir, o.export_every, o.force, model, state);
  std::vector<std::unique_ptr<PointCache>> caches;
  if (!o.pc2_path.empty())
    caches.push_back(
        std::make_unique<PointCache>(o.pc2_path, PointCacheFormat::pc2, o.export_every, model, state));
  if (!o.mdd_path.empty())
    caches.push_back(
        std::make_unique<PointCache>(o.mdd_path, PointCacheFormat::mdd, o.export_every, model, state));
  if (!caches.empty() && scene.params.tearing())
    progress_out
        << "clothsim: note: " << o.scene_path.string()
        << ": the cloth can tear; a point cache keeps every vertex and frame 0's faces, so a tear shows "
           "as stretched triangles (the OBJ sequence drops torn ones)\n";

  Progress progress(progress_out, o.progress_bar, total_frames);
  Instability instability;
  long frame = 0;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  while (frame < total_frames) {
    for (int s = 0; s < scene.params.simulation_steps; ++s)
      step(model, scene.colliders, scene.params, state, *ws, options);
    ++frame;
    instability = check_stability(model, state);
    if (instability.unstable) break;  // nothing non-finite reaches an export
    if (exporter) exporter->after_frame(model, state);
    for (auto& cache : caches) cache->after_frame(state);
    progress.update(frame, state.time / std::max(elapsed(), 1e-9));
  }
  const double wall = elapsed();
  // an unstable run's caches end with its last stable frame, as its OBJ sequence does
  for (auto& cache : caches) cache->finish();
  if (total_frames == 0) progress.update(0, 0.0);

  const bool finite = all_finite(state) && !instability.unstable;
  nlohmann::json summary = {
      {"scene", o.scene_path.string()},
      {"solver", solver_name(scene.params.solver)},
      {"frames", frame},
      {"steps", state.step_count},
      {"simulated_seconds", state.time},
      {"wall_seconds", wall},
      {"realtime_factor", wall > 0 ? state.time / wall : 0.0},
      {"particles", model.particle_count},
      {"springs", model.spring_count()},
      {"torn_springs", state.torn_springs},
      {"intact_triangles", intact_triangle_count(model, state)},
      {"finite", finite},
      {"simd", simd_target()},
      // the positions' bits (state_hash), as the Python module's Simulation.state_hash
      {"state_hash", state_hash(state)},
  };
  if (scene.params.solver == Solver::xpbd)
    summary["xpbd"] = {{"neighbour_builds", ws->xpbd.builds},
                       {"neighbour_searches", ws->xpbd.searches},
                       {"neighbour_updates", ws->xpbd.updates},
                       {"candidate_mends", ws->xpbd.mends},
                       {"neighbour_pairs", ws->xpbd.pair_i.size() + ws->xpbd.added.i.size()}};
  const StepProfile& prof = ws->profile;
  summary["stage_ms_per_step"] = {
      {"forces", 1e3 * prof.forces / std::max<double>(1, prof.steps)},
      {"integrate", 1e3 * prof.integrate / std::max<double>(1, prof.steps)},
      {"self_collision", 1e3 * prof.self_collision / std::max<double>(1, prof.steps)},
      {"colliders", 1e3 * prof.colliders / std::max<double>(1, prof.steps)},
      {"provot", 1e3 * prof.provot / std::max<double>(1, prof.steps)},
  };
  // the step's scratch goes before the crossing count builds its tree: the
  // run's peak memory is the stepping's
  ws.reset();
  // Non-finite numbers have no JSON form; an unstable run reports null there.
  if (finite) {
    summary["centroid"] = vec_json(centroid(state));
    summary["lowest_point"] = vec_json(lowest_point(state));
    summary["max_stretch"] = max_stretch(model, state);
    summary["edges_through_triangles"] = count_edges_through_triangles(model, state);
  } else {
    summary["centroid"] = summary["lowest_point"] = summary["max_stretch"] = nullptr;
  }
  if (instability.unstable) {
    summary["unstable"] = {{"step", instability.step}, {"particle", instability.particle},
                           {"reason", instability.reason}};
  }
  const std::string text = summary.dump(2);
  out << text << "\n";
  if (!o.summary_path.empty()) write_file_atomically(o.summary_path, text + "\n");
  if (instability.unstable) {
    progress_out << "clothsim: the simulation became unstable at step " << instability.step << ": " << instability.reason
        << " (try a smaller ks or more simulation_steps)\n";
    return 3;
  }
  return 0;
}

}  // namespace clothsim
