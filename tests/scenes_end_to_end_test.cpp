// The shipped scenes after 1 to 3 simulated seconds behave as the assignment says.
#include <gtest/gtest.h>

#include "clothsim/cloth_metrics.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

TEST(Scenes, Pinned2HangsFromItsTwoPins) {
  test::Run run(test::shipped_scene("pinned2.json"));
  run.seconds(2.0);
  const ClothModel& m = run.model;
  EXPECT_EQ(run.state.get(m.index(0, 0)), m.rest_position[m.index(0, 0)]);
  EXPECT_EQ(run.state.get(m.index(49, 0)), m.rest_position[m.index(49, 0)]);
  EXPECT_NEAR(run.state.position[0][m.index(49, 0)], 1.0, 1e-15);
  // the far edge has swung down below the pins
  EXPECT_LT(run.state.position[1][m.index(25, 49)], 0.2);
  EXPECT_LT(centroid(run.state).y(), 0.7);
  EXPECT_TRUE(all_finite(run.state));
  EXPECT_LT(max_stretch(m, run.state), 1.15);
}

TEST(Scenes, SphereDrapesWithNoMassInsideTheSphere) {
  test::Run run(test::shipped_scene("sphere.json"));
  const Sphere& s = run.scene.colliders.spheres[0];
  const auto [after_collisions, after_step] =
      test::deepest_while_running(run, 2.0, [&](const Vec3& p) { return s.radius - (p - s.origin).norm(); });
  // Provot runs after the collisions (the assignment's order) and can pull a
  // stretched spring's ends into the sphere; the next collision moves such a
  // mass from that last position only (1 - friction) of the way out. Measured:
  // 0.03 mm after the collisions, 0.11 mm after Provot; bound both at 2% of
  // the thickness, the collisions' below Provot's.
  EXPECT_LT(after_step, 0.02 * run.model.thickness);
  EXPECT_LT(after_collisions, after_step);
  std::printf("deepest inside the sphere: %.3g m after collisions, %.3g m after Provot\n", after_collisions,
              after_step);
  // it drapes: the top rests on the sphere, the corners hang below the equator
  const Vec3 top = run.state.get(run.model.index(25, 25));
  EXPECT_NEAR((top - s.origin).norm(), s.radius, 2e-3);
  EXPECT_LT(run.state.position[1][0], s.origin.y());
  EXPECT_TRUE(all_finite(run.state));
}

TEST(Scenes, PlaneComesToRestAboveThePlane) {
  test::Run run(test::shipped_scene("plane.json"));
  run.seconds(0.5);
  const double falling = kinetic_energy(run.model, run.scene.params, run.state);
  run.seconds(2.5);
  for (int i = 0; i < run.model.particle_count; ++i) {
    EXPECT_GT(run.state.position[1][i], 0.0) << "mass " << i;
    EXPECT_LT(run.state.position[1][i], 0.01) << "mass " << i;
  }
  // Lying on the plane it keeps a small ripple (measured 0.0003 to 0.6 J
  // from 1.5 s on) against about 215 J while falling.
  EXPECT_LT(kinetic_energy(run.model, run.scene.params, run.state), 0.01 * falling);
}

TEST(Scenes, SelfCollisionFoldsOntoItselfInsteadOfPassingThrough) {
  Scene with = test::shipped_scene("selfCollision.json");
  Scene without = with;
  without.params.self_collision = SelfCollisionMode::off;
  test::Run on(with), off(without);
  on.seconds(2.0);
  off.seconds(2.0);
  const double thickness = on.model.thickness;
  const int pairs_on = test::close_far_pairs(on.model, on.state, thickness);
  const int pairs_off = test::close_far_pairs(off.model, off.state, thickness);
  std::printf("pairs closer than the thickness: self-collision on %d, off %d\n", pairs_on, pairs_off);
  EXPECT_GT(pairs_off, 500);                 // without it the cloth collapses into itself
  EXPECT_LT(pairs_on * 10, pairs_off);        // with it, a small fraction of that
  EXPECT_TRUE(all_finite(on.state));
  for (int i = 0; i < on.model.particle_count; ++i) ASSERT_GT(on.state.position[1][i], 0.0);
}

}  // namespace
}  // namespace clothsim
