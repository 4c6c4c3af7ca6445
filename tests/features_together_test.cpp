// The extensions at once (scene/together.json): a tearing cloth in a
// gusty wind, dropped on a box that circles and spins, with self-collision on.
#include <gtest/gtest.h>

#include <cmath>

#include "clothsim/cloth_metrics.h"
#include "clothsim/colliders.h"
#include "clothsim/tearing.h"
#include "test_support.h"

namespace clothsim {
namespace {

// How deep p lies inside the box at its pose at time t (> 0 inside).
double depth_in_box(const Box& box, double t, const Vec3& p) {
  const Vec3 base = box.motion.pose(motion_centre(box), t).apply_inverse(p);
  const Vec3 local = box.rotation.transpose() * (base - box.center);
  double depth = 1e9;
  for (int axis = 0; axis < 3; ++axis) depth = std::min(depth, box.half_extents[axis] - std::abs(local[axis]));
  return depth;
}

TEST(FeaturesTogether, TearingWindMovingBoxAndSelfCollisionStaySound) {
  test::Run run(test::shipped_scene("together.json"));
  const SimParams& params = run.scene.params;
  ASSERT_TRUE(params.tearing());
  ASSERT_TRUE(params.wind.enabled());
  ASSERT_NE(params.self_collision, SelfCollisionMode::off);
  const Box& box = run.scene.colliders.boxes.at(0);
  ASSERT_TRUE(box.motion.moves());
  double deepest = 0.0;
  for (int frame = 0; frame < 180; ++frame) {  // 2 s
    run.frames(1);
    for (int i = 0; i < run.model.particle_count; ++i) {
      ASSERT_TRUE(run.state.get(i).allFinite()) << "frame " << frame << " mass " << i;
      deepest = std::max(deepest, depth_in_box(box, run.state.time, run.state.get(i)));
    }
  }
  // the box punched through: springs tore and their triangles left the mesh
  EXPECT_GT(run.state.torn_springs, 100);
  EXPECT_LT(intact_triangle_count(run.model, run.state), run.model.triangles.size());
  // no mass inside the moving box (Provot, after the colliders, may leave 2% of a thickness)
  EXPECT_LT(deepest, 0.02 * run.model.thickness);
  // the intact springs are held near Provot's 1.1 (torn ones are not springs any more)
  EXPECT_LT(max_stretch(run.model, run.state), 1.1 * 1.01);
}

TEST(FeaturesTogether, TheWindMovesTheTornClothDownwind) {
  test::Run windy(test::shipped_scene("together.json"));
  Scene calm_scene = test::shipped_scene("together.json");
  calm_scene.params.wind.speed = 0.0;
  test::Run calm(calm_scene);
  windy.seconds(1.5);
  calm.seconds(1.5);
  // the mean wind blows along +x (and a little +z): the cloth ends further downwind
  const double shift = centroid(windy.state).x() - centroid(calm.state).x();
  EXPECT_GT(shift, 0.005) << "centroid moved " << shift << " m downwind";
}

TEST(FeaturesTogether, OneAndTwoThreadsAgreeBitForBit) {
  test::Run one(test::shipped_scene("together.json")), two(test::shipped_scene("together.json"));
  one.options.threads = 1;
  two.options.threads = 2;
  one.seconds(0.5);
  two.seconds(0.5);
  EXPECT_EQ(state_hash(one.state), state_hash(two.state));
  EXPECT_EQ(one.state.torn_springs, two.state.torn_springs);
}

}  // namespace
}  // namespace clothsim
