#pragma once
// The SIMD target a kernel file is being compiled for. The build compiles
// every kernel file (core/CMakeLists.txt, CLOTHSIM_KERNEL_SOURCES) once per
// target with one CLOTHSIM_SIMD_TARGET_<NAME> defined; the file's code sits
// between CLOTHSIM_SIMD_BEGIN and CLOTHSIM_SIMD_END, in the namespace
// clothsim::<name> and under `#pragma GCC target`, so each target's copy has
// its own symbols and only it uses that target's instructions. Headers
// (standard library, Eigen, clothsim/) are included before the BEGIN: their
// inline functions stay baseline code (one definition across targets) and are
// still inlined into the target's functions.
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

// clang-format off
#if defined(CLOTHSIM_SIMD_TARGET_AVX512)
#define CLOTHSIM_SIMD_NS avx512
#define CLOTHSIM_SIMD_AVX512 1
#define CLOTHSIM_SIMD_AVX2 1
#define CLOTHSIM_SIMD_SSE4 1
// x86-64-v4's instruction sets, as sets rather than an -march (a different
// arch would stop GCC inlining the baseline header functions)
#define CLOTHSIM_SIMD_ISA "avx512f,avx512dq,avx512vl,avx512bw,avx512cd,avx2,avx,fma,bmi,bmi2,lzcnt,movbe,popcnt,sse4.2"
#elif defined(CLOTHSIM_SIMD_TARGET_AVX2)
#define CLOTHSIM_SIMD_NS avx2
#define CLOTHSIM_SIMD_AVX2 1
#define CLOTHSIM_SIMD_SSE4 1
#define CLOTHSIM_SIMD_ISA "avx2,avx,fma,bmi,bmi2,lzcnt,movbe,popcnt,sse4.2"  // x86-64-v3's less f16c (no half floats here; clang 14 cannot test for it)
#elif defined(CLOTHSIM_SIMD_TARGET_SSE4)
#define CLOTHSIM_SIMD_NS sse4
#define CLOTHSIM_SIMD_SSE4 1
#define CLOTHSIM_SIMD_ISA "popcnt,sse4.2,sse4.1,ssse3,sse3"  // x86-64-v2's
#elif defined(CLOTHSIM_SIMD_TARGET_SSE2)
#define CLOTHSIM_SIMD_NS sse2  // the x86-64 baseline: the compiler's own flags
#define CLOTHSIM_SIMD_BASELINE 1
#elif defined(CLOTHSIM_SIMD_TARGET_NEON)
#define CLOTHSIM_SIMD_NS neon  // aarch64's baseline, which has NEON
#define CLOTHSIM_SIMD_BASELINE 1
#elif defined(CLOTHSIM_SIMD_TARGET_SCALAR)
#define CLOTHSIM_SIMD_NS scalar  // any other processor: the compiler's own flags
#define CLOTHSIM_SIMD_BASELINE 1
#else
#error "a kernel file is compiled once per SIMD target: define CLOTHSIM_SIMD_TARGET_<NAME> (core/CMakeLists.txt)"
#endif

#define CLOTHSIM_SIMD_DO_PRAGMA(text) _Pragma(#text)
#if defined(CLOTHSIM_SIMD_ISA) && defined(__clang__)
#define CLOTHSIM_SIMD_PRAGMA_ON(isa) CLOTHSIM_SIMD_DO_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define CLOTHSIM_SIMD_PRAGMA_OFF CLOTHSIM_SIMD_DO_PRAGMA(clang attribute pop)
#elif defined(CLOTHSIM_SIMD_ISA)
#define CLOTHSIM_SIMD_PRAGMA_ON(isa) CLOTHSIM_SIMD_DO_PRAGMA(GCC push_options) CLOTHSIM_SIMD_DO_PRAGMA(GCC target(isa))
#define CLOTHSIM_SIMD_PRAGMA_OFF CLOTHSIM_SIMD_DO_PRAGMA(GCC pop_options)
#else
#define CLOTHSIM_SIMD_PRAGMA_ON(isa)
#define CLOTHSIM_SIMD_PRAGMA_OFF
#define CLOTHSIM_SIMD_ISA
#endif

#define CLOTHSIM_SIMD_BEGIN CLOTHSIM_SIMD_PRAGMA_ON(CLOTHSIM_SIMD_ISA) namespace clothsim::CLOTHSIM_SIMD_NS {
#define CLOTHSIM_SIMD_END } CLOTHSIM_SIMD_PRAGMA_OFF
// clang-format on
