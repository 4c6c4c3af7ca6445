// Determinism as Box2D tests it: a fixed hash of the state after one
// simulated second of every seed scene, on 1, 2, 3, 4 and 8 threads (more
// than the cores: the team's threads then take turns). Every thread count and
// every SIMD target must give these bits; a changed hash names its scene. The
// SIMD target is the CLOTHSIM_SIMD the test runs under (tests/CMakeLists.txt
// runs the suite once per target it lists).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <ostream>
#include <string>
#include <tuple>

#include "clothsim/cloth_state.h"
#include "test_support.h"

namespace clothsim {
namespace {

struct Expected {
  const char* scene;
  std::uint64_t hash;  // state_hash(): FNV-1a over positions and last positions
};

// From the step that the plain reference (reference_step_test) agrees with
// bit for bit. A change to the numerics changes these: check the reference
// test first, then write the new values here.
constexpr Expected expected[] = {
    {"pinned2.json", 1810517517809769967u},
    {"pinned4.json", 1450664558204359156u},
    {"plane.json", 10549128194568346197u},
    {"selfCollision.json", 14040337512377070656u},
    {"sphere.json", 11869688249413855146u},
};

std::string simd_target() {
  const char* name = std::getenv("CLOTHSIM_SIMD");
  return name && *name ? name : "default";
}

void PrintTo(const Expected& e, std::ostream* out) { *out << e.scene; }

class Determinism : public ::testing::TestWithParam<std::tuple<Expected, int>> {};

TEST_P(Determinism, OneSimulatedSecondHasTheFixedHash) {
  const auto& [want, threads] = GetParam();
  test::Run run(test::shipped_scene(want.scene));
  run.options.threads = threads;
  run.seconds(1.0);
  ASSERT_EQ(run.state.step_count, 2700u);  // 90 frames/s x 30 steps: a whole second
  EXPECT_EQ(state_hash(run.state), want.hash)
      << want.scene << " on " << threads << " thread(s), SIMD target " << simd_target()
      << ": the state after one simulated second changed";
}

std::string name_of(const ::testing::TestParamInfo<std::tuple<Expected, int>>& info) {
  std::string scene = std::get<0>(info.param).scene;
  scene = scene.substr(0, scene.find('.'));
  return scene + "_" + std::to_string(std::get<1>(info.param)) + "threads";
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, Determinism,
                         ::testing::Combine(::testing::ValuesIn(expected), ::testing::Values(1, 2, 3, 4, 8)),
                         name_of);

}  // namespace
}  // namespace clothsim
