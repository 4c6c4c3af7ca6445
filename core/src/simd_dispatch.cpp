// Run-time choice of the SIMD target (clothsim/simd.h), and step.h's entry
// points, which call the chosen target's copy (simd_kernels.h).
#include <atomic>
#include <cstdlib>
#include <iterator>

#include "clothsim/simd.h"
#include "simd_kernels.h"

namespace clothsim {

#define CLOTHSIM_SIMD_TABLE(ns)     \
  namespace ns {                    \
  extern const SimdKernels kernels; \
  }
#if defined(__x86_64__)
CLOTHSIM_SIMD_TABLE(avx512)
CLOTHSIM_SIMD_TABLE(avx2)
CLOTHSIM_SIMD_TABLE(sse4)
CLOTHSIM_SIMD_TABLE(sse2)
#elif defined(__aarch64__)
CLOTHSIM_SIMD_TABLE(neon)
#else
CLOTHSIM_SIMD_TABLE(scalar)
#endif
#undef CLOTHSIM_SIMD_TABLE

namespace {

struct Target {
  const char* name;
  const SimdKernels* kernels;
  bool (*supported)();
};

// Best first. The x86 sets are those the targets compile for (simd_target.h);
// __builtin_cpu_supports also checks that the OS saves the wider registers.
#if defined(__x86_64__)
const Target targets[] = {
    {"avx512", &avx512::kernels,
     [] {
       return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
              __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
              __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx2") &&
              __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
     }},
    {"avx2", &avx2::kernels,
     [] {
       return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
              __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt") &&
              __builtin_cpu_supports("sse4.2");
     }},
    {"sse4", &sse4::kernels,
     [] {
       return __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("sse4.1") &&
              __builtin_cpu_supports("ssse3") && __builtin_cpu_supports("popcnt");
     }},
    {"sse2", &sse2::kernels, [] { return true; }},
};
#elif defined(__aarch64__)
const Target targets[] = {{"neon", &neon::kernels, [] { return true; }}};
#else
const Target targets[] = {{"scalar", &scalar::kernels, [] { return true; }}};
#endif

std::string target_names() {
  std::string names;
  for (const Target& t : targets) names += (names.empty() ? "" : ", ") + std::string(t.name);
  return names;
}

// The target called `name`, or a SimdTargetError saying why not; `source`
// names where the name came from.
const Target& find_target(std::string_view name, const std::string& source) {
  for (const Target& t : targets) {
    if (name != t.name) continue;
    if (!t.supported())
      throw SimdTargetError(source + ": SIMD target '" + std::string(name) +
                            "' is not supported by this machine's processor (supported: " +
                            [] {
                              std::string s;
                              for (const std::string& n : supported_simd_targets())
                                s += (s.empty() ? "" : ", ") + n;
                              return s;
                            }() +
                            ")");
    return t;
  }
  throw SimdTargetError(source + ": unknown SIMD target '" + std::string(name) +
                        "' (this build has: " + target_names() + ")");
}

const Target& initial_target() {
  const char* env = std::getenv("CLOTHSIM_SIMD");
  if (env != nullptr && *env != '\0') return find_target(env, "CLOTHSIM_SIMD");
  for (const Target& t : targets)
    if (t.supported()) return t;
  return std::end(targets)[-1];
}

std::atomic<const Target*> chosen{nullptr};

const Target& active() {
  const Target* t = chosen.load(std::memory_order_acquire);
  if (t == nullptr) {
    t = &initial_target();
    chosen.store(t, std::memory_order_release);
  }
  return *t;
}

const SimdKernels& kernels() { return *active().kernels; }

}  // namespace

std::string simd_target() { return active().name; }

std::vector<std::string> supported_simd_targets() {
  std::vector<std::string> names;
  for (const Target& t : targets)
    if (t.supported()) names.push_back(t.name);
  return names;
}

void use_simd_target(std::string_view name) {
  chosen.store(&find_target(name, "use_simd_target"), std::memory_order_release);
}

void step(const ClothModel& model, const Colliders& colliders, const SimParams& params, ClothState& state,
          StepWorkspace& workspace, const StepOptions& options) {
  kernels().step(model, colliders, params, state, workspace, options);
}

void simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                    ClothState& state, StepWorkspace& workspace, int steps, const StepOptions& options) {
  kernels().simulate_steps(model, colliders, params, state, workspace, steps, options);
}

void accumulate_spring_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                              StepWorkspace& ws) {
  kernels().accumulate_spring_forces(model, params, state, ws);
}

void accumulate_wind_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                            StepWorkspace& ws) {
  kernels().accumulate_wind_forces(model, params, state, ws);
}

void integrate_verlet(const ClothModel& model, const SimParams& params, ClothState& state,
                      StepWorkspace& ws) {
  kernels().integrate_verlet(model, params, state, ws);
}

void self_collide(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws) {
  kernels().self_collide(model, params, state, ws);
}

void collide_objects(const ClothModel& model, const Colliders& colliders, ClothState& state,
                     const StepWorkspace& ws, double dt) {
  kernels().collide_objects(model, colliders, state, ws, dt);
}

int enforce_provot(const ClothModel& model, ClothState& state) {
  return kernels().enforce_provot(model, state);
}

void provot_correct(Vec3& pa, bool a_pinned, Vec3& pb, bool b_pinned, double rest_length) {
  kernels().provot_correct(pa, a_pinned, pb, b_pinned, rest_length);
}

Vec3 self_collision_push(const Vec3& pi, const Vec3& pj, double thickness) {
  return kernels().self_collision_push(pi, pj, thickness);
}

int keys_and_buckets(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                     double bx, double by, double bz, std::uint32_t mask, CellKey* __restrict key,
                     std::uint32_t* __restrict bucket, int begin, int end) {
  return kernels().keys_and_buckets(x, y, z, bx, by, bz, mask, key, bucket, begin, end);
}

}  // namespace clothsim
