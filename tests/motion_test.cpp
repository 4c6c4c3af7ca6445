// Moving colliders (docs/motion.md): poses against hand computation, the
// moving-frame response, cloths carried by friction, no mass left inside a
// moving shape, the scene keys and their errors, pinning between steps.
#include "clothsim/motion.h"

#include <gtest/gtest.h>

#include "expect_vec3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "clothsim/cloth_metrics.h"
#include "clothsim/colliders.h"
#include "clothsim/errors.h"
#include "clothsim/obj_loader.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

constexpr double pi = 3.14159265358979323846;

using test::expect_near;

// ---- poses ----

TEST(MotionPose, NoMotionIsStaticAndTheIdentity) {
  const Motion m;
  EXPECT_FALSE(m.moves());
  expect_near(m.pose({1, 2, 3}, 5.0).apply({0.3, -1, 2}), {0.3, -1, 2}, 0);
}

TEST(MotionPose, VelocityDriftsTheCentre) {
  Motion m;
  m.velocity = {0.5, 0, -0.25};
  EXPECT_TRUE(m.moves());
  expect_near(m.offset(2.0), {1.0, 0, -0.5});
  expect_near(m.pose({1, 1, 1}, 2.0).apply({1, 2, 1}), {2.0, 2, 0.5});
}

TEST(MotionPose, OscillationIsASineOfThePeriod) {
  Motion m;
  m.oscillation_amplitude = {0.2, 0, 0};
  m.oscillation_period = 4.0;
  expect_near(m.offset(1.0), {0.2, 0, 0});   // a quarter period: the full amplitude
  expect_near(m.offset(2.0), {0, 0, 0}, 1e-15);
  expect_near(m.offset(3.0), {-0.2, 0, 0});
  m.oscillation_phase = pi / 2;  // a cosine
  expect_near(m.offset(0.0), {0.2, 0, 0});
}

TEST(MotionPose, CircleGoesCounterClockwiseAboutItsAxisFromX) {
  Motion m;
  m.circle_radius = 0.3;
  m.circle_period = 2.0;
  m.circle_axis = {0, 1, 0};
  // u = x; axis x u = y x x = -z
  expect_near(circle_start_direction(m.circle_axis), {1, 0, 0});
  expect_near(m.offset(0.0), {0.3, 0, 0});
  expect_near(m.offset(0.5), {0, 0, -0.3});
  expect_near(m.offset(1.0), {-0.3, 0, 0});
  // an axis along x starts from z instead
  expect_near(circle_start_direction({1, 0, 0}), {0, 0, 1});
}

TEST(MotionPose, SpinTurnsAboutTheCentre) {
  Motion m;
  m.spin_axis = {0, 1, 0};
  m.spin_rate = pi / 2;  // a quarter turn per second
  const Vec3 c(1, 0, 1);
  // (2, 0, 1) is c + x; a quarter turn about +y takes x to -z
  expect_near(m.pose(c, 1.0).apply({2, 0.5, 1}), {1, 0.5, 0});
  expect_near(m.pose(c, 1.0).apply(c), c);
  expect_near(m.pose(c, 1.0).apply_inverse({1, 0.5, 0}), {2, 0.5, 1});
}

TEST(MotionPose, RampGoesLinearlyThenHolds) {
  Motion m;
  m.ramp_from = {0, 0, 0};
  m.ramp_to = {1, 0, 0};
  m.ramp_start = 1.0;
  m.ramp_end = 2.0;
  EXPECT_TRUE(m.moves());
  expect_near(m.offset(0.5), {0, 0, 0});
  expect_near(m.offset(1.25), {0.25, 0, 0});
  expect_near(m.offset(3.0), {1, 0, 0});
}

// ---- the response in the moving frame ----

TEST(MovingResponse, StaticShapesGiveExactlyTheStaticResponse) {
  Sphere s;
  s.friction = 0.3;
  const Vec3 pos(0.1, 0.7, 0.2), last(0.1, 1.1, 0.25);
  EXPECT_EQ(ShapeInStep(s, 3.0, 3.1).collide(pos, last), collide_sphere(s, pos, last));
  Colliders c;
  c.spheres.push_back(s);
  EXPECT_EQ(collide_all(c, pos, last, 3.0, 3.1), collide_sphere(s, pos, last));
}

TEST(MovingResponse, StickyMovingSphereCarriesTheLastPosition) {
  Sphere s;
  s.friction = 1.0;
  s.motion.velocity = {2, 0, 0};
  const double t0 = 0.5, t1 = 0.51;  // the sphere moves 0.02 m in x
  const Vec3 last(0, 1.0, 0);        // on top of it at t0 (origin (1, 0, 0))
  const Vec3 last_world = last + Vec3(1, 0, 0), pos = Vec3(1.0, 0.99, 0);
  // friction 1: the mass stays at its last position carried by the sphere
  expect_near(ShapeInStep(s, t0, t1).collide(pos, last_world), last_world + Vec3(0.02, 0, 0));
}

TEST(MovingResponse, FrictionlessMovingSphereGoesToItsSurfaceAtTheEndPose) {
  Sphere s;
  s.motion.velocity = {0, 1, 0};
  const Vec3 pos(0.0, 1.05, 0.0), last(0.0, 1.06, 0.0);  // inside once the sphere rose 0.1 m
  // at t1 = 0.1 the origin is (0, 0.1, 0): the tangent point is (0, 1.1, 0)
  expect_near(ShapeInStep(s, 0.0, 0.1).collide(pos, last), {0, 1.1, 0}, 1e-15);
}

TEST(MovingResponse, StickySpinningBoxCarriesTheMassRoundItsCentre) {
  Box b;
  b.half_extents = {1, 0.5, 1};
  b.friction = 1.0;
  b.motion.spin_axis = {0, 1, 0};
  b.motion.spin_rate = 1.0;  // rad/s
  const double dt = 0.01;
  const Vec3 last(0.5, 0.5 + surface_offset, 0), pos(0.5, 0.49, 0);  // pushed into the top face
  const Vec3 carried = Eigen::AngleAxisd(dt, Vec3::UnitY()) * last;
  expect_near(ShapeInStep(b, 0.0, dt).collide(pos, last), carried);
}

TEST(MovingResponse, UntouchedMassesKeepTheirExactPosition) {
  Capsule c;
  c.radius = 0.2;
  c.friction = 0.5;
  c.motion.spin_axis = {1, 1, 0};
  c.motion.spin_rate = 0.3;
  c.motion.velocity = {0.1, 0.2, 0.3};
  const Vec3 pos(0.123456789, 0.8, 0.3), last(0.1, 0.9, 0.3);
  EXPECT_EQ(ShapeInStep(c, 1.0, 1.001).collide(pos, last), pos);
}

TEST(MovingResponse, MovingPlaneBringsACrossedMassBackAtItsEndPose) {
  Plane p;
  p.motion.velocity = {0, 1, 0};  // rises 0.01 m over the step
  const Vec3 last(0.2, 0.005, 0), pos(0.2, 0.008, 0);  // above it at t0, below it at t1
  expect_near(ShapeInStep(p, 0.0, 0.01).collide(pos, last), {0.2, 0.01 + surface_offset, 0}, 1e-15);
}

TEST(MovingResponse, MovingMeshMatchesTheSameMovingBox) {
  // a unit cube as a mesh and as a box, both moving and spinning about their
  // common centre (0.5, 0.5, 0.5): the mesh's base-frame path and the box's
  // posed-shape path give the same response to a mass pushed in through the top
  const MeshCollider cube_mesh = build_mesh_collider(
      parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n",
                "cube.obj"),
      {0, 0, 0}, 1.0, 0.4, "cube.obj");
  MeshCollider mesh = cube_mesh;
  Box box;
  box.center = {0.5, 0.5, 0.5};
  box.friction = 0.4;
  Motion m;
  m.velocity = {0.3, 0.1, 0};
  m.spin_axis = Vec3(0.2, 1, 0.1).normalized();
  m.spin_rate = 2.0;
  mesh.motion = box.motion = m;
  const double t0 = 0.25, t1 = 0.26;
  // a mass that was on the top face at t0 and is pushed 5 mm into it at t1
  const RigidPose start = m.pose({0.5, 0.5, 0.5}, t0), end = m.pose({0.5, 0.5, 0.5}, t1);
  const Vec3 last = start.apply({0.4, 1.0 + surface_offset, 0.6});
  const Vec3 pos = end.apply({0.45, 0.995, 0.62});
  const Vec3 by_mesh = ShapeInStep(mesh, t0, t1).collide(pos, last);
  const Vec3 by_box = ShapeInStep(box, t0, t1).collide(pos, last);
  expect_near(by_mesh, by_box, 1e-12);
  EXPECT_GT((by_mesh - pos).norm(), 1e-3);  // it was pushed out
}

// ---- cloths on moving shapes ----

// A flat 1 m cloth (20 x 20) 0.1 m above a 2 m x 0.2 m x 2 m slab that slides
// along x at 0.3 m/s from the start.
Scene cloth_on_sliding_slab(double friction) {
  Scene scene = parse_scene(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 20,
                                         "num_height_points": 20, "thickness": 0.012},
                               "frames_per_sec": 90, "simulation_steps": 30, "self_collision": false})",
                            "slab");
  Box slab;
  slab.center = {0.5, 0.8, 0.5};
  slab.half_extents = {1.0, 0.1, 1.0};
  slab.friction = friction;
  slab.motion.velocity = {0.3, 0, 0};
  scene.colliders.boxes.push_back(slab);
  return scene;
}

TEST(MovingCloth, FrictionCarriesAClothOnASlidingSlab) {
  double travel[2];
  const double frictions[2] = {0.8, 0.0};
  for (int k = 0; k < 2; ++k) {
    test::Run run(cloth_on_sliding_slab(frictions[k]));
    run.seconds(0.5);  // landed (0.1 m fall: 0.14 s) and settled
    const double x0 = centroid(run.state).x();
    run.seconds(1.0);
    travel[k] = centroid(run.state).x() - x0;
    std::printf("friction %.1f: centroid moved %.4f m, the slab %.4f m\n", frictions[k], travel[k], 0.3);
  }
  // with friction the cloth goes with the slab (a little behind: Verlet's damping
  // slows it in the steps it rests just above the surface, out of contact)
  EXPECT_NEAR(travel[0], 0.3, 0.02);
  EXPECT_LT(std::abs(travel[1]), 0.03);       // without it the slab slides out from under it
}

TEST(MovingCloth, SpinningBoxTurnsTheClothOnIt) {
  // a 2 m square box turning at 30 deg/s about y under a 1 m cloth with friction:
  // after the cloth lands, a corner turns about the centre with the box
  Scene scene = cloth_on_sliding_slab(0.9);
  Box& box = scene.colliders.boxes[0];
  box.motion = Motion{};
  box.motion.spin_axis = {0, 1, 0};
  box.motion.spin_rate = pi / 6;
  test::Run run(std::move(scene));
  run.seconds(0.5);
  const int corner = run.model.index(19, 19);
  const Vec3 c(0.5, 0, 0.5);
  auto angle = [&] {
    const Vec3 r = run.state.get(corner) - c;
    return std::atan2(-r.z(), r.x());  // counter-clockwise about +y
  };
  const double a0 = angle();
  run.seconds(1.0);
  double turned = angle() - a0;
  std::printf("corner turned %.4f rad, the box %.4f rad\n", turned, pi / 6);
  EXPECT_NEAR(turned, pi / 6, 0.05 * pi / 6);
}

// The deepest any mass is inside a sphere that goes round a circle and spins
// under a falling cloth, right after each collision stage, for 1.5 s;
// `touching`: the most masses within 2 mm of its surface at one step.
double deepest_in_moving_sphere(double friction, int& touching) {
  Scene scene = parse_scene(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 20,
                                         "num_height_points": 20, "thickness": 0.012},
                               "sphere": {"origin": [0.5, 0.5, 0.5], "radius": 0.25,
                                          "motion": {"circle": {"radius": 0.15, "period": 2},
                                                     "spin": {"axis": [1, 0, 0], "degrees_per_second": 90}}},
                               "frames_per_sec": 90, "simulation_steps": 30, "self_collision": false})",
                            "circle");
  scene.colliders.spheres[0].friction = friction;
  test::Run run(std::move(scene));
  const Sphere& s = run.scene.colliders.spheres[0];
  const double dt = run.scene.params.dt();
  double deepest = 0.0;
  touching = 0;
  for (int k = 0; k < 2700 * 1.5; ++k) {
    accumulate_spring_forces(run.model, run.scene.params, run.state, run.ws);
    integrate_verlet(run.model, run.scene.params, run.state, run.ws);
    collide_objects(run.model, run.scene.colliders, run.state, run.ws, dt);
    const Vec3 origin = s.motion.pose(s.origin, run.state.time + dt).apply(s.origin);
    int now_touching = 0;
    for (int i = 0; i < run.model.particle_count; ++i) {
      const double depth = s.radius - (run.state.get(i) - origin).norm();
      deepest = std::max(deepest, depth);
      now_touching += depth > -2e-3;
    }
    touching = std::max(touching, now_touching);
    enforce_provot(run.model, run.state);
    run.state.time += dt;
  }
  return deepest;
}

TEST(MovingCloth, NoMassEndsInsideASphereOnACircleAfterTheCollisionStage) {
  int touching = 0;
  // without friction every mass found inside goes to the surface at the sphere's end pose
  EXPECT_LE(deepest_in_moving_sphere(0.0, touching), 1e-12);
  EXPECT_GT(touching, 20);  // the cloth lies on the sphere, so contact was tested
  // with friction the response blends toward the carried last position, which
  // Provot's pull (after the previous collision stage) can leave inside, as on
  // a static sphere: the same 0.1 mm bound as the static shapes' after Provot
  const double deepest = deepest_in_moving_sphere(0.3, touching);
  std::printf("friction 0.3: deepest after the collision stage %.3g m\n", deepest);
  EXPECT_LT(deepest, 1e-4);
  EXPECT_GT(touching, 20);
}

// ---- scene keys ----

std::string scene_with(const std::string& colliders) {
  return R"({"cloth": {"width": 1, "height": 1, "num_width_points": 3, "num_height_points": 3}, )" + colliders +
         "}";
}

std::string error_of(const std::string& colliders) {
  try {
    parse_scene(scene_with(colliders), "s.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MotionSceneKeys, EveryShapeReadsAMotion) {
  const Scene s = parse_scene(
      scene_with(R"("sphere": {"origin": [0, 0, 0], "radius": 1,
                               "motion": {"velocity": [1, 2, 3],
                                          "oscillation": {"amplitude": [0, 0.1, 0], "period": 2, "phase_deg": 90},
                                          "circle": {"radius": 0.5, "period": 4, "axis": [0, 0, 2]},
                                          "spin": {"axis": [0, 3, 0], "degrees_per_second": 180}}},
                    "plane": {"point": [0, 0, 0], "normal": [0, 1, 0], "motion": {"velocity": [1, 0, 0]}},
                    "box": {"center": [0, 0, 0], "half_extents": [1, 1, 1], "motion": {"velocity": [0, 1, 0]}},
                    "capsule": {"a": [0, 0, 0], "b": [1, 0, 0], "radius": 1, "motion": {"velocity": [0, 0, 1]}})"),
      "s.json");
  const Motion& m = s.colliders.spheres[0].motion;
  EXPECT_EQ(m.velocity, Vec3(1, 2, 3));
  EXPECT_EQ(m.oscillation_amplitude, Vec3(0, 0.1, 0));
  EXPECT_DOUBLE_EQ(m.oscillation_period, 2);
  EXPECT_DOUBLE_EQ(m.oscillation_phase, pi / 2);
  EXPECT_DOUBLE_EQ(m.circle_radius, 0.5);
  EXPECT_DOUBLE_EQ(m.circle_period, 4);
  EXPECT_EQ(m.circle_axis, Vec3(0, 0, 1));
  EXPECT_EQ(m.spin_axis, Vec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(m.spin_rate, pi);
  EXPECT_EQ(s.colliders.planes[0].motion.velocity, Vec3(1, 0, 0));
  EXPECT_EQ(s.colliders.boxes[0].motion.velocity, Vec3(0, 1, 0));
  EXPECT_EQ(s.colliders.capsules[0].motion.velocity, Vec3(0, 0, 1));
  const Scene plain = parse_scene(scene_with(R"("sphere": {"origin": [0, 0, 0], "radius": 1})"), "s.json");
  EXPECT_FALSE(plain.colliders.spheres[0].motion.moves());
}

TEST(MotionSceneKeys, ShippedMotionScenesLoadAndMove) {
  const Scene sphere = test::shipped_scene("movingSphere.json");
  ASSERT_EQ(sphere.colliders.spheres.size(), 1u);
  EXPECT_TRUE(sphere.colliders.spheres[0].motion.moves());
  const Scene box = test::shipped_scene("spinningBox.json");
  ASSERT_EQ(box.colliders.boxes.size(), 1u);
  EXPECT_NE(box.colliders.boxes[0].motion.spin_rate, 0.0);
}

TEST(MotionSceneKeys, BadValuesNameTheFileAndJsonPath) {
  const std::string sphere = R"("sphere": {"origin": [0, 0, 0], "radius": 1, "motion": )";
  EXPECT_EQ(error_of(sphere + "[1, 2]}"), "s.json: sphere.motion: expected an object, got array [1,2]");
  EXPECT_EQ(error_of(sphere + R"({"speed": 1}})"),
            "s.json: sphere.motion.speed: unknown key (expected one of: velocity, oscillation, circle, spin)");
  EXPECT_EQ(error_of(sphere + R"({"velocity": [1, 0]}})"),
            "s.json: sphere.motion.velocity: expected an array of 3 numbers, got array [1,0]");
  EXPECT_EQ(error_of(sphere + R"({"oscillation": {"amplitude": [1, 0, 0], "period": 0}}})"),
            "s.json: sphere.motion.oscillation.period: expected a number > 0, got 0");
  EXPECT_EQ(error_of(sphere + R"({"oscillation": {"period": 1}}})"),
            "s.json: sphere.motion.oscillation.amplitude: missing required key");
  EXPECT_EQ(error_of(sphere + R"({"circle": {"radius": -1, "period": 1}}})"),
            "s.json: sphere.motion.circle.radius: expected a number > 0, got -1");
  EXPECT_EQ(error_of(sphere + R"({"circle": {"radius": 1, "period": 1, "axis": [0, 0, 0]}}})"),
            "s.json: sphere.motion.circle.axis: expected a non-zero vector, got [0,0,0]");
  EXPECT_EQ(error_of(sphere + R"({"spin": {"degrees_per_second": 10}}})"),
            "s.json: sphere.motion.spin.axis: missing required key");
  EXPECT_EQ(error_of(sphere + R"({"spin": {"axis": [0, 1, 0], "degrees_per_second": "fast"}}})"),
            "s.json: sphere.motion.spin.degrees_per_second: expected a number, got string \"fast\"");
  EXPECT_EQ(error_of(R"("box": [{"center": [0, 0, 0], "half_extents": [1, 1, 1]},
                                {"center": [0, 0, 0], "half_extents": [1, 1, 1], "motion": {"spin": 3}}])"),
            "s.json: box[1].motion.spin: expected an object, got number 3");
}

// ---- pinning between steps ----

TEST(Pinning, SetPinnedKeepsTheMassStillAndUnpinningFreesIt) {
  test::Run run(parse_scene(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 8,
                                         "num_height_points": 8, "pinned": [[0, 0]]}})",
                            "pins"));
  const int i = run.model.index(4, 4);
  run.model.set_pinned(i, true);
  EXPECT_EQ(run.model.pinned[i], 1);
  EXPECT_EQ(run.model.free_weight[i], 0.0);
  const Vec3 held = run.state.get(i);
  run.seconds(0.5);
  EXPECT_EQ(run.state.get(i), held);
  run.model.set_pinned(i, false);
  EXPECT_EQ(run.model.pinned[i], 0);
  EXPECT_EQ(run.model.free_weight[i], 1.0);
  run.seconds(0.2);
  EXPECT_LT(run.state.get(i).y(), held.y() - 0.01);  // falls once free
}

}  // namespace
}  // namespace clothsim
