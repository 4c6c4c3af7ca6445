#pragma once
// The functions of step.h (and hash_keys.h) that the kernel files define once per SIMD target
// (simd_target.h): a table of them per target, which simd_dispatch.cpp
// chooses from and the public functions of step.h call through.
#include "clothsim/step.h"
#include "hash_keys.h"

// X(name) for each entry point; a new public function of a kernel file joins here.
#define CLOTHSIM_SIMD_ENTRY_POINTS(X)                                                                  \
  X(step)                                                                                              \
  X(simulate_steps)                                                                                    \
  X(accumulate_spring_forces) X(accumulate_wind_forces) X(integrate_verlet) X(self_collide)            \
      X(collide_objects) X(enforce_provot) X(provot_correct) X(self_collision_push) \
          X(keys_and_buckets)

namespace clothsim {

struct SimdKernels {
#define CLOTHSIM_SIMD_FIELD(name) decltype(&::clothsim::name) name;
  CLOTHSIM_SIMD_ENTRY_POINTS(CLOTHSIM_SIMD_FIELD)
#undef CLOTHSIM_SIMD_FIELD
};

}  // namespace clothsim
