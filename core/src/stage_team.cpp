#include "clothsim/stage_team.h"

#include <omp.h>

#include <algorithm>

namespace clothsim {

Range share_of(int n, int part, int parts) {
  auto cut = [&](int k) { return k == parts ? n : std::min(n, (int)((long long)n * k / parts) & ~7); };
  return {cut(part), cut(part + 1)};
}

int machine_thread_count() { return std::max({omp_get_max_threads(), omp_get_num_procs(), 2}); }

int default_thread_count() { return omp_get_max_threads(); }

void StageTeam::run_region(int threads, void (*body)(StageTeam&, void*), void* context) {
  Shared shared;
  shared.mark = Clock::now();
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    shared.barrier.reset(omp_get_num_threads());
    StageTeam team(&shared, omp_get_thread_num(), omp_get_num_threads());
    body(team, context);
  }
}

}  // namespace clothsim
