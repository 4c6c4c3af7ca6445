#include "clothsim/simulation.h"

#include <gtest/gtest.h>

#include "clothsim/errors.h"
#include "test_support.h"

namespace clothsim {
namespace {

Scene small_scene() {
  return parse_scene(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 6, "num_height_points": 5,
                                   "pinned": [[0, 0]]},
                         "sphere": {"origin": [0.5, 0.5, 0.5], "radius": 0.2},
                         "plane": {"point": [0, 0, 0], "normal": [0, 1, 0]},
                         "box": {"center": [1, 2, 3], "half_extents": [0.1, 0.2, 0.3]}})",
                     "small");
}

TEST(Simulation, RunStepsFramesAsTheHeadlessRunnerLoopDoes) {
  const Scene scene = test::shipped_scene("sphere.json");
  Simulation sim(scene, 1);
  sim.run(3);
  // the headless runner's loop, written out
  const ClothModel model = build_cloth_model(scene.cloth);
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  for (int f = 0; f < 3; ++f)
    for (int s = 0; s < scene.params.simulation_steps; ++s)
      step(model, scene.colliders, scene.params, state, ws, {.threads = 1});
  EXPECT_EQ(sim.state(), state);
  EXPECT_EQ(sim.frames(), 3);
  EXPECT_EQ(sim.state().step_count, 90u);
}

TEST(Simulation, ResetBringsBackTheScenesPinsCollidersAndState) {
  Simulation sim(small_scene());
  sim.set_pinned(0, false);
  sim.set_pinned(7, true);
  sim.move_collider(ColliderKind::sphere, 0, RigidPose{Eigen::Matrix3d::Identity(), Vec3(0, -1, 0)});
  sim.run(2);
  EXPECT_EQ(sim.colliders().spheres[0].origin, Vec3(0.5, -0.5, 0.5));
  sim.reset();
  EXPECT_EQ(sim.model().pinned[0], 1);
  EXPECT_EQ(sim.model().pinned[7], 0);
  EXPECT_EQ(sim.model().free_weight[7], 1.0);
  EXPECT_EQ(sim.colliders().spheres[0].origin, Vec3(0.5, 0.5, 0.5));
  EXPECT_EQ(sim.state(), sim.model().initial_state());
  EXPECT_EQ(sim.frames(), 0);
}

TEST(Simulation, CollidersTurnAboutTheirCentreThenMove) {
  Simulation sim(small_scene());
  const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  sim.move_collider(ColliderKind::box, 0, RigidPose{quarter, Vec3(0.5, 0, 0)});
  EXPECT_TRUE(sim.colliders().boxes[0].center.isApprox(Vec3(1.5, 2, 3), 1e-15));
  EXPECT_TRUE(sim.colliders().boxes[0].rotation.isApprox(quarter, 1e-15));
  sim.move_collider(ColliderKind::plane, 0, RigidPose{quarter, Vec3(0, 0.25, 0)});
  EXPECT_TRUE(sim.colliders().planes[0].point.isApprox(Vec3(0, 0.25, 0)));
  EXPECT_TRUE(sim.colliders().planes[0].normal.isApprox(Vec3(-1, 0, 0)));
  EXPECT_THROW(sim.move_collider(ColliderKind::capsule, 0, RigidPose{}), Error);
  EXPECT_THROW(sim.move_collider(ColliderKind::sphere, -1, RigidPose{}), Error);
  EXPECT_EQ(parse_collider_kind("box"), ColliderKind::box);
  EXPECT_THROW(parse_collider_kind("cone"), Error);
}

TEST(Simulation, BadParametersAndMassesAreRefusedAndChangeNothing) {
  Simulation sim(small_scene());
  SimParams p = sim.params();
  p.damping = 101;
  EXPECT_THROW(sim.set_params(p), ParamError);
  EXPECT_EQ(sim.params().damping, 0.2);
  p.damping = 1;
  sim.set_params(p);
  EXPECT_EQ(sim.params().damping, 1.0);
  try {
    sim.set_pinned(30, true);
    FAIL() << "mass 30 of 30 was pinned";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "mass 30 is out of range (the cloth has 30 masses)");
  }
  EXPECT_THROW(sim.run(-1), Error);
  EXPECT_THROW(Simulation(small_scene(), -1), ParamError);
}

}  // namespace
}  // namespace clothsim
