// When the point self-collision test can hold a cloth, and the warning when not.
#include "clothsim/self_collision_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "clothsim/scene.h"
#include "test_support.h"

namespace clothsim {
namespace {

Scene shipped(const std::string& name) { return load_scene(test::scene_dir() / (name + ".json")); }

// The seed's selfCollision scene scaled to n x n, thickness scaled with the spacing.
Scene scaled_fold(int n) {
  Scene s = shipped("selfCollision");
  s.cloth.num_width_points = s.cloth.num_height_points = n;
  s.cloth.thickness = 0.0095 * 50.0 / n;
  return s;
}

PointSelfCollisionReach reach_of(const Scene& s) {
  return point_self_collision_reach(build_cloth_model(s.cloth), s.params);
}

std::string warning_of(const Scene& s) {
  return point_self_collision_warning(build_cloth_model(s.cloth), s.params);
}

TEST(PointSelfCollisionReach, SeedFoldByHand) {
  const PointSelfCollisionReach r = reach_of(shipped("selfCollision"));  // 1 m, 50 x 50, 9.5 mm, 90 x 30
  EXPECT_DOUBLE_EQ(r.guard, 0.019);
  EXPECT_NEAR(r.cell_reach, std::sqrt(2.0) / 2 / 49, 1e-15);
  EXPECT_NEAR(r.stopped_speed, 0.019 * 90 * std::sqrt(30.0), 1e-12);  // 9.37 m/s
  EXPECT_NEAR(r.fold_speed, std::sqrt(2 * 9.8 * 1.0), 1e-12);         // 4.43 m/s
  EXPECT_TRUE(r.holds());
}

TEST(PointSelfCollisionReach, FineFoldIsTooFastForTheEasedPush) {
  // 200 x 200: 2 thickness 4.75 mm covers the 3.55 mm cells, but stops only 2.34 m/s
  const PointSelfCollisionReach r = reach_of(scaled_fold(200));
  EXPECT_TRUE(r.cells_covered());
  EXPECT_NEAR(r.stopped_speed, 0.00475 * 90 * std::sqrt(30.0), 1e-12);
  EXPECT_FALSE(r.folds_stopped());
  const std::string w = warning_of(scaled_fold(200));
  EXPECT_EQ(
      w,
      "the point self-collision cannot keep this cloth from passing through itself: 2 x thickness (4.75 mm) "
      "stops masses coming in at up to 2.3 m/s, and a fold of this cloth under gravity reaches 4.4 m/s; use "
      "\"self_collision\": \"robust\" or \"solver\": \"xpbd\"");
  // four times the steps per frame doubles the speed it stops: 4.68 m/s
  Scene more_steps = scaled_fold(200);
  more_steps.params.simulation_steps = 120;
  EXPECT_EQ(warning_of(more_steps), "");
}

TEST(PointSelfCollisionReach, CoarseCellsLetMassesThrough) {
  Scene s = shipped("robustFold");  // 16 x 16 over 1 m: cells of 6.67 cm, 2 thickness 19 mm
  EXPECT_EQ(warning_of(s), "") << "robust mode: nothing to warn of";
  s.params.self_collision = SelfCollisionMode::point;
  const PointSelfCollisionReach r = reach_of(s);
  EXPECT_NEAR(r.cell_reach, std::sqrt(2.0) / 2 / 15, 1e-15);
  EXPECT_FALSE(r.cells_covered());
  EXPECT_EQ(
      warning_of(s),
      "the point self-collision cannot keep this cloth from passing through itself: 2 x thickness (19 mm) "
      "is below the 47.1 mm from a grid cell's middle to its corners, so masses of another layer pass "
      "through the cells untouched; use \"self_collision\": \"robust\" or \"solver\": \"xpbd\"");
  s.params.self_collision = SelfCollisionMode::off;
  EXPECT_EQ(warning_of(s), "");
}

TEST(PointSelfCollisionReach, NoShippedSceneWarns) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::scene_dir())) {
    if (entry.path().extension() != ".json") continue;
    const Scene s = load_scene(entry.path());
    EXPECT_EQ(point_self_collision_warning(build_cloth_model(s.cloth), s.params), "") << entry.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 19);
}

}  // namespace
}  // namespace clothsim
