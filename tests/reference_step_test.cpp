// The library's step (grid sweeps, threads, Jacobi self-collision) against the
// scalar reference written straight from the assignment.
#include "reference_step.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <utility>

#include "clothsim/cloth_metrics.h"
#include "clothsim/simd.h"
#include "clothsim/step.h"
#include "clothsim/tearing.h"
#include "test_support.h"

namespace clothsim {
namespace {

double max_difference(const ClothState& fast, const test::ReferenceState& ref) {
  double worst = 0.0;
  for (int i = 0; i < fast.particle_count(); ++i) worst = std::max(worst, (fast.get(i) - ref.position[i]).norm());
  return worst;
}

// A scene stepped `steps` times by the library and by the reference, side by side.
struct BothSteps {
  BothSteps(Scene s, int steps)
      : scene(std::move(s)),
        model(build_cloth_model(scene.cloth)),
        fast(model.initial_state()),
        ref(test::reference_initial_state(model)),
        ws(model) {
    for (int k = 0; k < steps; ++k) {
      step(model, scene.colliders, scene.params, fast, ws,
           {.threads = 2});  // one thread: the same bits (step_test)
      test::reference_step(model, scene.colliders, scene.params, ref);
    }
  }
  Scene scene;
  ClothModel model;
  ClothState fast;
  test::ReferenceState ref;
  StepWorkspace ws;
};

int one_second(const Scene& s) { return s.params.frames_per_sec * s.params.simulation_steps; }

// Each case runs under every SIMD target this machine supports (clothsim/simd.h):
// every target's kernels must give the reference's bits.
class AgainstReference : public ::testing::TestWithParam<std::tuple<const char*, std::string>> {
 protected:
  void SetUp() override { use_simd_target(std::get<1>(GetParam())); }
  void TearDown() override { use_simd_target(supported_simd_targets().front()); }
};

std::string case_name(const ::testing::TestParamInfo<AgainstReference::ParamType>& info) {
  std::string scene = std::get<0>(info.param);
  scene = scene.substr(0, scene.find('.'));
  return scene + "_" + std::get<1>(info.param);
}

// One simulated second (2700 steps) of every seed scene, and of the wind
// scene (turbulent wind on every triangle: the same wind.h functions, summed
// per mass in triangle order, as the reference's plain triangle loop). The library sums each
// mass's forces in the order the flat spring list visits them and compiles
// without FMA contraction (ISO C++ mode), so on one thread or two it rounds
// exactly as the reference does: any difference at all is a bug.
TEST_P(AgainstReference, OneSimulatedSecondAgrees) {
  const Scene scene = test::shipped_scene(std::get<0>(GetParam()));
  const BothSteps run(scene, one_second(scene));
  EXPECT_EQ(simd_target(), std::get<1>(GetParam()));
  EXPECT_EQ(max_difference(run.fast, run.ref), 0.0);
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, AgainstReference,
                         ::testing::Combine(::testing::Values("pinned2.json", "pinned4.json", "sphere.json",
                                                              "plane.json", "selfCollision.json", "wind.json",
                                                              "tear.json"),
                                            ::testing::ValuesIn(supported_simd_targets())),
                         case_name);

// The tear scene spring for spring: the same springs tear, at the same steps
// (the positions above would drift apart at once otherwise), and the count agrees.
TEST(AgainstReference, TearingBreaksTheSameSprings) {
  const Scene scene = test::shipped_scene("tear.json");
  const BothSteps run(scene, one_second(scene));
  int torn = 0;
  for (std::size_t k = 0; k < run.model.spring_count(); ++k) {
    EXPECT_EQ(is_spring_alive(run.model, run.fast, k), run.ref.spring_alive[k]) << "spring " << k;
    torn += !run.ref.spring_alive[k];
  }
  EXPECT_GT(torn, 0);
  EXPECT_EQ(run.fast.torn_springs, torn);
}

TEST(AgainstReference, DisabledSpringTypesAgreeToo) {
  Scene scene = test::shipped_scene("pinned2.json");
  scene.params.enable_shearing = false;
  scene.params.enable_bending = false;
  const BothSteps run(scene, 900);
  EXPECT_EQ(max_difference(run.fast, run.ref), 0.0);
}

// The original updates masses in place during self-collision (mass i sees
// masses before it already moved); the library computes every correction from
// the same positions. The fold is chaotic, so individual masses end up
// centimetres apart after 1 s; what must agree is the outcome: where the cloth
// is, and that it does not pass through itself.
TEST(AgainstReference, JacobiSelfCollisionFoldsLikeTheOriginalInPlaceOrder) {
  Scene scene = test::shipped_scene("selfCollision.json");
  const ClothModel model = build_cloth_model(scene.cloth);
  test::ReferenceState jacobi = test::reference_initial_state(model);
  test::ReferenceState in_place = jacobi;
  const int steps = scene.params.frames_per_sec * scene.params.simulation_steps;
  for (int k = 0; k < steps; ++k) {
    test::reference_step(model, scene.colliders, scene.params, jacobi, test::SelfCollisionOrder::jacobi);
    test::reference_step(model, scene.colliders, scene.params, in_place, test::SelfCollisionOrder::gauss_seidel);
  }
  auto to_state = [&](const test::ReferenceState& r) {
    ClothState s = model.initial_state();
    for (int i = 0; i < model.particle_count; ++i) s.set(i, r.position[i]);
    return s;
  };
  const ClothState a = to_state(jacobi), b = to_state(in_place);
  const double centroid_gap = (centroid(a) - centroid(b)).norm();
  const int pairs_a = test::close_far_pairs(model, a, model.thickness);
  const int pairs_b = test::close_far_pairs(model, b, model.thickness);
  std::printf("jacobi vs in-place after 1 s: centroid gap %.3g m, close pairs %d vs %d\n", centroid_gap, pairs_a,
              pairs_b);
  EXPECT_LT(centroid_gap, model.thickness);
  EXPECT_LT(pairs_a, 50);
  EXPECT_LT(pairs_b, 50);
}

}  // namespace
}  // namespace clothsim
