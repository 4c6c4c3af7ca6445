#pragma once
// The SIMD target the step's kernels run with. The library holds a copy of
// each kernel per target this processor family has (x86-64: avx512, avx2,
// sse4, sse2; aarch64: neon) and uses the best one the machine supports, or
// the one named by the environment variable CLOTHSIM_SIMD. Every target
// gives the same bits.
#include <string>
#include <string_view>
#include <vector>

#include "clothsim/errors.h"

namespace clothsim {

// CLOTHSIM_SIMD (or use_simd_target's argument) names no target of this
// build, or one this machine cannot run.
class SimdTargetError : public Error {
 public:
  using Error::Error;
};

// The target in use: chosen at the first call (of this or of any step
// function) from CLOTHSIM_SIMD when set, else the best supported. Throws
// SimdTargetError for a bad CLOTHSIM_SIMD.
std::string simd_target();

// This build's targets that this machine can run, best first.
std::vector<std::string> supported_simd_targets();

// Switches every later step to the target `name` (tests and comparisons);
// throws SimdTargetError when it is not one of supported_simd_targets().
void use_simd_target(std::string_view name);

}  // namespace clothsim
