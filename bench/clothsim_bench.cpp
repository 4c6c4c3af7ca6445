// clothsim-bench: the realtime factor table of docs/performance.md, on 1 and 2 threads.
// Each row warms up for 0.25 simulated seconds, then times chunks of steps
// (at least 0.4 s of wall time each) and reports the median.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_scenes.h"
#include "clothsim/simd.h"
#include "clothsim/stability.h"
#include "clothsim/step.h"

namespace {

using namespace clothsim;

struct Row {
  std::string name;
  Scene scene;
};

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

nlohmann::json measure(const Row& row, int threads, int repeats, double chunk_seconds) {
  const ClothModel model = build_cloth_model(row.scene.cloth);
  ClothState state = model.initial_state();
  StepWorkspace ws(model, row.scene.params.solver);
  const StepOptions options{.threads = threads};
  const SimParams& p = row.scene.params;
  const int steps_per_second = p.frames_per_sec * p.simulation_steps;
  simulate_steps(model, row.scene.colliders, p, state, ws, steps_per_second / 4, options);
  ws.profile.reset();
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    long steps = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    while (elapsed < chunk_seconds) {
      simulate_steps(model, row.scene.colliders, p, state, ws, p.simulation_steps, options);
      steps += p.simulation_steps;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    rates.push_back(steps / elapsed);
  }
  std::sort(rates.begin(), rates.end());
  const double median = rates[rates.size() / 2];
  const StepProfile& prof = ws.profile;
  auto ms = [&](double seconds) { return 1e3 * seconds / static_cast<double>(prof.steps); };
  return {{"row", row.name},
          {"solver", solver_name(p.solver)},
          {"particles", model.particle_count},
          {"ks", p.ks},
          {"stability_load", estimate_stability(model, p).load()},
          {"self_collision", p.self_collision != SelfCollisionMode::off},
          {"threads", threads},
          {"simd", simd_target()},
          {"steps_per_second", median},
          {"steps_per_second_min", rates.front()},
          {"steps_per_second_max", rates.back()},
          {"realtime_factor", median / steps_per_second},
          {"stage_ms",
           {{"forces", ms(prof.forces)},
            {"integrate", ms(prof.integrate)},
            {"self_collision", ms(prof.self_collision)},
            {"colliders", ms(prof.colliders)},
            {"provot", ms(prof.provot)}}},
          {"peak_rss_mb", peak_rss_mb()}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"clothsim-bench: realtime factor at 90 frames/s x 30 steps/frame"};
  std::string json_path;
  std::vector<int> thread_counts{1, 2};
  std::vector<int> sizes{200, 400};
  std::vector<std::string> solvers{"verlet", "xpbd"};
  int repeats = 5;
  double chunk = 0.4;
  bool small_only = false;
  app.add_option("--json", json_path, "Also write the results as JSON to this file");
  app.add_option("--threads", thread_counts, "Thread counts to measure (default 1 2)");
  app.add_option("--sizes", sizes, "Scaled selfCollision sizes N (N x N) to measure (default 200 400)");
  app.add_option("--repeats", repeats, "Timed chunks per row; the median is reported (default 5)");
  app.add_option("--chunk", chunk, "Minimum wall seconds per timed chunk (default 0.4)");
  app.add_flag("--small-only", small_only, "Only the 50 x 50 rows");
  app.add_option("--solvers", solvers, "Solvers to measure each row with (default verlet xpbd)")
      ->check(CLI::IsMember({"verlet", "xpbd"}));
  CLI11_PARSE(app, argc, argv);

  std::vector<Row> rows;
  for (bool sc : {true, false})
    for (const char* name : {"pinned2", "sphere", "plane", "selfCollision"}) {
      Scene s = bench::seed_scene(name);
      s.params.self_collision = sc ? SelfCollisionMode::point : SelfCollisionMode::off;
      rows.push_back({std::string(name) + " 50x50" + (sc ? " sc on" : " sc off"), s});
    }
  rows.push_back({"wind 45x30 (scene/wind.json)", bench::seed_scene("wind")});
  if (!small_only)
    for (int n : sizes) {
      const std::string name = "selfCollision " + std::to_string(n) + "x" + std::to_string(n) + " sc on";
      const Scene as_defined = bench::scaled_self_collision(n);
      rows.push_back({name, as_defined});
      // past the explicit limit the row times Provot holding a jittering cloth:
      // also time the stiffest material the step keeps stable (docs/stability.md)
      const Scene stable = bench::within_stability_limit(as_defined, advised_stability_load);
      if (stable.params.ks < as_defined.params.ks)
        rows.push_back({name + " ks " + std::to_string(static_cast<int>(stable.params.ks)), stable});
    }

  nlohmann::json results = nlohmann::json::array();
  try {
    std::printf("simd target: %s\n", simd_target().c_str());
  } catch (const SimdTargetError& e) {
    std::fprintf(stderr, "clothsim-bench: %s\n", e.what());
    return 2;
  }
  std::printf("%-36s %-6s %7s %12s %8s  %s\n", "row", "solver", "threads", "steps/s", "RTF",
              "ms/step: forces integrate self-coll colliders provot | peak MB");
  for (const Row& base : rows) {
    for (const std::string& solver : solvers) {
    Row row = base;
    use_solver(row.scene, *solver_from_name(solver));
    // the stable-ks rows are the explicit step's limit: xpbd has none
    if (row.scene.params.solver == Solver::xpbd && row.name.find(" ks ") != std::string::npos) continue;
    for (int t : thread_counts) {
      const nlohmann::json r = measure(row, t, repeats, chunk);
      const auto& st = r["stage_ms"];
      std::printf("%-36s %-6s %7d %12.0f %8.2f  %.4f %.4f %.4f %.4f %.4f | %.0f\n", row.name.c_str(), solver.c_str(), t,
                  r["steps_per_second"].get<double>(), r["realtime_factor"].get<double>(),
                  st["forces"].get<double>(), st["integrate"].get<double>(), st["self_collision"].get<double>(),
                  st["colliders"].get<double>(), st["provot"].get<double>(), r["peak_rss_mb"].get<double>());
      std::fflush(stdout);
      results.push_back(r);
    }
    }
  }
  if (!json_path.empty()) std::ofstream(json_path) << results.dump(2) << "\n";
  return 0;
}
