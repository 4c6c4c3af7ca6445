#pragma once
// The headless runner: simulates a scene without a window, exports OBJ
// frames and point caches and writes a JSON summary.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>

#include "clothsim/sim_params.h"

namespace clothsim {

struct HeadlessOptions {
  std::filesystem::path scene_path;
  std::optional<long> frames;            // how long: frames, or
  std::optional<double> seconds;         // simulated seconds (default 5 s)
  std::optional<std::uint64_t> seed;     // overrides the scene's seed
  std::filesystem::path export_dir;      // empty: no OBJ export
  std::filesystem::path pc2_path;        // empty: no PC2 point cache (point_cache.h)
  std::filesystem::path mdd_path;        // empty: no MDD point cache
  long export_every = 1;                 // frames between exports (OBJ frames and cache samples)
  std::filesystem::path summary_path;    // empty: printed only
  bool force = false;                    // write into a non-empty export directory
  int threads = 0;                       // 0: the stepper's choice (StepOptions::threads)
  std::optional<Solver> solver;          // overrides the scene's "solver"
  bool progress_bar = false;             // redraw a bar (a terminal) or print a line every few seconds
};

// Returns the process exit code: 0 done, 3 the simulation became unstable.
// Scene and export errors are thrown (clothsim::Error) for the front end.
int run_headless(const HeadlessOptions& options, std::ostream& out, std::ostream& progress);

}  // namespace clothsim
