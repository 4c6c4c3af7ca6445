// This target's table of entry points (simd_kernels.h): a kernel file, so it
// is compiled once per target and takes the addresses of that target's copies.
#include "simd_kernels.h"

#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN

#define CLOTHSIM_SIMD_DECLARE(name) decltype(::clothsim::name) name;
CLOTHSIM_SIMD_ENTRY_POINTS(CLOTHSIM_SIMD_DECLARE)
#undef CLOTHSIM_SIMD_DECLARE

#define CLOTHSIM_SIMD_ADDRESS(name) &name,
extern const SimdKernels kernels = {CLOTHSIM_SIMD_ENTRY_POINTS(CLOTHSIM_SIMD_ADDRESS)};
#undef CLOTHSIM_SIMD_ADDRESS

CLOTHSIM_SIMD_END
