// Tearing (tearing.h, docs/tearing.md): which springs break, that torn ones
// exert no force and are not held by Provot, that the mesh, normals and OBJ
// follow, and the shipped tear scene.
#include "clothsim/tearing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "clothsim/cloth_mesh.h"
#include "clothsim/cloth_metrics.h"
#include "clothsim/errors.h"
#include "clothsim/obj_export.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

ClothModel grid(int n, int m, double width = 1.0, double height = 1.0) {
  ClothSpec spec;
  spec.num_width_points = n;
  spec.num_height_points = m;
  spec.width = width;
  spec.height = height;
  return build_cloth_model(spec);
}

// Two masses 1 m apart on x (one structural spring, rest 1 m), 0.5 kg each.
struct TwoMasses {
  TwoMasses() {
    spec.num_width_points = 2;
    spec.num_height_points = 1;
    params.density = 1.0;
    params.ks = 100;
    params.damping = 0;
    params.self_collision = SelfCollisionMode::off;
    params.tear_stretch = 1.5;
    model = build_cloth_model(spec);
    state = model.initial_state();
  }
  // Both at rest (last = now), mass 1 at x = length.
  void place(double length) { state.position[0][1] = state.last_position[0][1] = length; }
  float& alive() { return state.spring_alive[0][1]; }  // structural left, slot a = mass 1
  ClothSpec spec;
  SimParams params;
  ClothModel model;
  ClothState state;
};

int count_faces(const std::string& obj) {
  std::istringstream in(obj);
  int faces = 0;
  for (std::string line; std::getline(in, line);) faces += line.rfind("f ", 0) == 0;
  return faces;
}

// Springs whose mask is 0, counted through the flat list.
int dead_springs(const ClothModel& model, const ClothState& state) {
  int dead = 0;
  for (std::size_t k = 0; k < model.spring_count(); ++k) dead += !is_spring_alive(model, state, k);
  return dead;
}

TEST(Tearing, InitialStateCopiesTheModelsSpringsAllIntact) {
  const ClothModel m = grid(5, 4);
  const ClothState s = m.initial_state();
  for (int f = 0; f < spring_family_count; ++f) {
    const std::vector<double>& exists = m.spring_families[f].exists;
    EXPECT_EQ(s.spring_alive[f], std::vector<float>(exists.begin(), exists.end()));
  }
  EXPECT_EQ(s.torn_springs, 0);
  EXPECT_EQ(dead_springs(m, s), 0);
  EXPECT_EQ(intact_triangle_count(m, s), m.triangles.size());
}

// Every spring of the flat list is found at its own family slot, also on
// grids 1 and 2 wide where two families share an offset.
TEST(Tearing, SpringSlotFindsEachFlatSpringsFamilySlot) {
  for (const auto& [n, rows] : {std::pair{5, 4}, std::pair{2, 5}, std::pair{3, 3}, std::pair{1, 4}}) {
    const ClothModel m = grid(n, rows);
    std::set<std::pair<int, int>> seen;
    for (std::size_t k = 0; k < m.spring_count(); ++k) {
      const SpringSlot s = spring_slot(m, m.spring_b[k], m.spring_a[k]);  // either order
      ASSERT_TRUE(s.valid()) << n << " x " << rows << ", spring " << k;
      const SpringFamily& fam = m.spring_families[s.family];
      EXPECT_EQ(s.slot, m.spring_a[k]);
      EXPECT_EQ(fam.type, m.spring_type[k]);
      EXPECT_EQ(m.spring_a[k] - fam.offset, m.spring_b[k]);
      EXPECT_TRUE(seen.insert({s.family, s.slot}).second) << "two springs on one slot";
    }
  }
  const ClothModel m = grid(5, 4);
  EXPECT_FALSE(spring_slot(m, m.index(0, 0), m.index(3, 0)).valid());  // three apart: no spring
}

// Hand case: rest 1 m, tear at 1.5 x rest. 1.6 m tears, 1.4 m and exactly
// 1.5 m (not longer than the limit) do not.
TEST(Tearing, SpringPastTheLimitTearsAndOneBelowDoesNot) {
  for (const auto& [length, tears] : {std::pair{1.6, true}, std::pair{1.4, false}, std::pair{1.5, false}}) {
    TwoMasses t;
    t.place(length);
    EXPECT_EQ(tear_springs(t.model, t.params, t.state), tears ? 1 : 0) << length;
    EXPECT_EQ(t.alive(), tears ? 0.0 : 1.0);
    EXPECT_EQ(t.state.torn_springs, tears ? 1 : 0);
    EXPECT_EQ(is_spring_alive(t.model, t.state, 0), !tears);
    EXPECT_EQ(t.state.get(1), Vec3(length, 1, 0)) << "the tear stage moves nothing";
  }
}

TEST(Tearing, ATornSpringIsNotCountedTwice) {
  TwoMasses t;
  t.place(1.6);
  EXPECT_EQ(tear_springs(t.model, t.params, t.state), 1);
  EXPECT_EQ(tear_springs(t.model, t.params, t.state), 0);
  EXPECT_EQ(t.state.torn_springs, 1);
}

TEST(Tearing, MaxStretchLooksOnlyAtIntactSprings) {
  TwoMasses t;
  t.place(1.6);
  EXPECT_DOUBLE_EQ(max_stretch(t.model, t.state), 1.6);
  tear_springs(t.model, t.params, t.state);
  EXPECT_EQ(max_stretch(t.model, t.state), 0.0);  // no spring left
}

TEST(Tearing, OffTearsNothing) {
  TwoMasses t;
  t.params.tear_stretch = 0;
  t.place(5.0);
  EXPECT_EQ(tear_springs(t.model, t.params, t.state), 0);
  EXPECT_EQ(t.alive(), 1.0);
}

// A 3 x 1 row, all pinned (the step moves nothing): mass 1 moved to x = 0.9
// stretches 0-1 to 1.8 x rest and squeezes 1-2 to 0.2 x; the bending spring
// 0-2 stays at rest. With the limit at 1.5, one step tears exactly 0-1.
TEST(Tearing, StepTearsOnlyTheSpringPastTheLimit) {
  ClothSpec spec;
  spec.num_width_points = 3;
  spec.num_height_points = 1;
  spec.pinned = {{0, 0}, {1, 0}, {2, 0}};
  const ClothModel m = build_cloth_model(spec);
  ClothState s = m.initial_state();
  s.position[0][1] = s.last_position[0][1] = 0.9;
  SimParams p;
  p.tear_stretch = 1.5;
  StepWorkspace ws(m);
  step(m, {}, p, s, ws);
  EXPECT_EQ(s.torn_springs, 1);
  ASSERT_EQ(m.spring_count(), 3u);  // structural 1-0, 2-1, bending 2-0
  EXPECT_FALSE(is_spring_alive(m, s, 0));
  EXPECT_TRUE(is_spring_alive(m, s, 1));
  EXPECT_TRUE(is_spring_alive(m, s, 2));
  EXPECT_EQ(s.spring_alive[0][1], 0.0);
  EXPECT_EQ(s.spring_alive[0][2], 1.0);
  EXPECT_EQ(s.spring_alive[4][2], 1.0);
}

// A torn spring pulls on nothing: both masses fall freely, x untouched, and
// Provot does not pull them back to 1.1 m either.
TEST(Tearing, TornSpringExertsNoForceAndProvotLeavesItAlone) {
  TwoMasses t;
  t.place(1.3);  // past Provot's 1.1, below the tear limit
  t.alive() = 0.0;
  StepWorkspace ws(t.model);
  accumulate_spring_forces(t.model, t.params, t.state, ws);
  EXPECT_EQ(ws.family_force[0][0][1], 0.0);
  step(t.model, {}, t.params, t.state, ws);
  const double dt = t.params.dt();
  EXPECT_EQ(t.state.position[0][0], 0.0);
  EXPECT_EQ(t.state.position[0][1], 1.3);
  EXPECT_NEAR(t.state.position[1][0], 1.0 - 9.8 * dt * dt, 1e-15);
  EXPECT_NEAR(t.state.position[1][1], 1.0 - 9.8 * dt * dt, 1e-15);
  // the same spring intact: Hooke pulls (30 N on 0.5 kg) and Provot brings it to 1.1 m
  TwoMasses held;
  held.place(1.3);
  step(held.model, {}, held.params, held.state, ws);
  EXPECT_NEAR((held.state.get(1) - held.state.get(0)).norm(), 1.1, 1e-12);
}

TEST(Tearing, ProvotSkipsTornSpringsOnly) {
  const ClothModel m = grid(3, 1);  // springs 1-0, 2-1 (rest 0.5), bending 2-0 (rest 1)
  ClothState s = m.initial_state();
  for (int i = 0; i < 3; ++i) s.position[0][i] *= 2.0;  // every spring at 2 x rest
  s.spring_alive[0][1] = 0.0;                          // 1-0 torn
  s.spring_alive[4][2] = 0.0;                          // bending 2-0 torn
  enforce_provot(m, s);
  // only 2-1 was held: half the 0.45 m excess to each end
  EXPECT_EQ(s.position[0][0], 0.0);
  EXPECT_NEAR(s.position[0][1], 1.0 + 0.225, 1e-15);
  EXPECT_NEAR(s.position[0][2], 2.0 - 0.225, 1e-15);
}

// The stage leaves everything else alone: with a limit no spring reaches,
// tearing on gives the same state, bit for bit, as tearing off.
TEST(Tearing, UnreachedLimitGivesTheSameBitsAsTearingOff) {
  test::Run off(test::shipped_scene("pinned2.json"));
  Scene on_scene = test::shipped_scene("pinned2.json");
  on_scene.params.tear_stretch = 1000.0;
  test::Run on(on_scene);
  off.frames(30);
  on.frames(30);
  EXPECT_EQ(on.state.torn_springs, 0);
  EXPECT_TRUE(on.state == off.state);
}

// A 3 x 3 grid, 8 triangles. Tearing the middle row's structural spring
// (1,1)-(2,1) drops the two triangles it bounds from the OBJ.
TEST(Tearing, ObjOfATornClothHasFewerFaces) {
  const ClothModel m = grid(3, 3);
  ClothState s = m.initial_state();
  EXPECT_EQ(count_faces(cloth_to_obj(m, s)), 8);
  const SpringSlot slot = spring_slot(m, m.index(2, 1), m.index(1, 1));
  s.spring_alive[slot.family][slot.slot] = 0.0;
  s.torn_springs = 1;
  EXPECT_EQ(intact_triangle_count(m, s), 6u);
  const std::string obj = cloth_to_obj(m, s);
  EXPECT_EQ(count_faces(obj), 6);
  // OBJ vertices are 1-based: masses 4 and 5 are "5/" and "6/"
  std::istringstream in(obj);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("f ", 0) == 0) {
      EXPECT_FALSE(line.find(" 5/") != std::string::npos && line.find(" 6/") != std::string::npos) << line;
    }
  }
}

// A 2 x 2 grid: triangle 0 = (0, 2, 1) flat, triangle 1 = (1, 2, 3) tilted by
// lifting mass 3. Tearing 3-1 drops triangle 1: masses 1 and 2 then take
// triangle 0's normal alone, mass 3 (no triangle left) the default (0, 1, 0).
// The air pushes only on cloth that is there: a torn triangle gets no wind.
// 2 x 2 grid: mass 3 lies only in triangle 1 = (1, 2, 3); tearing 3-1 drops it.
TEST(Tearing, WindSkipsTornTriangles) {
  const ClothModel m = grid(2, 2);
  SimParams params;
  params.tear_stretch = 2.0;
  params.wind.direction = Vec3(0, 1, 0);  // straight through the flat (xz) cloth
  params.wind.speed = 5.0;
  ClothState s = m.initial_state();
  StepWorkspace ws(m);
  accumulate_wind_forces(m, params, s, ws);
  const double intact_push = ws.wind_force[1][3];
  EXPECT_GT(intact_push, 0.0);
  const double mass1_both = ws.wind_force[1][1];
  const SpringSlot slot = spring_slot(m, 3, 1);
  s.spring_alive[slot.family][slot.slot] = 0.0;
  accumulate_wind_forces(m, params, s, ws);
  EXPECT_EQ(ws.wind_force[1][3], 0.0);  // only in the torn triangle
  // mass 1 keeps triangle 0's third: the two triangles have equal area and normal, so half
  EXPECT_NEAR(ws.wind_force[1][1], 0.5 * mass1_both, 1e-15);
  EXPECT_GT(ws.wind_force[1][0], 0.0);
}

TEST(Tearing, NormalsComeOnlyFromIntactTriangles) {
  const ClothModel m = grid(2, 2);
  ClothState s = m.initial_state();
  s.position[1][3] += 0.5;
  std::vector<Vec3> normals;
  compute_vertex_normals(m, s, normals);
  EXPECT_GT(std::abs(normals[1].z()) + std::abs(normals[1].x()), 0.1);  // tilted by triangle 1
  const Vec3 flat = normals[0];
  EXPECT_NEAR(std::abs(flat.y()), 1.0, 1e-15);
  const SpringSlot slot = spring_slot(m, 3, 1);
  s.spring_alive[slot.family][slot.slot] = 0.0;
  EXPECT_TRUE(triangle_intact(m, s, 0));
  EXPECT_FALSE(triangle_intact(m, s, 1));
  compute_vertex_normals(m, s, normals);
  EXPECT_EQ(normals[1], flat);
  EXPECT_EQ(normals[2], flat);
  EXPECT_EQ(normals[3], Vec3(0, 1, 0));
}

TEST(Tearing, SceneKeyIsReadAndBadValuesNameTheFileAndKey) {
  const std::string head = R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4)";
  EXPECT_EQ(parse_scene(head + "}}", "ok.json").params.tear_stretch, 0.0);
  EXPECT_EQ(parse_scene(head + R"(, "tear_stretch": 1.6}})", "ok.json").params.tear_stretch, 1.6);
  EXPECT_EQ(parse_scene(head + R"(, "tear_stretch": 0}})", "ok.json").params.tear_stretch, 0.0);
  const std::pair<const char*, const char*> bad[] = {
      {"0.5", "bad.json: cloth.tear_stretch: expected 0 (no tearing) or a number > 1 (x rest length), got 0.5"},
      {"1", "bad.json: cloth.tear_stretch: expected 0 (no tearing) or a number > 1 (x rest length), got 1"},
      {"-2", "bad.json: cloth.tear_stretch: expected 0 (no tearing) or a number > 1 (x rest length), got -2"},
      {"\"1.5\"", "bad.json: cloth.tear_stretch: expected a number, got string \"1.5\""},
  };
  for (const auto& [value, message] : bad) {
    try {
      parse_scene(head + ", \"tear_stretch\": " + value + "}}", "bad.json");
      ADD_FAILURE() << "no error for " << value;
    } catch (const SceneError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}

TEST(Tearing, PanelValuesAreValidated) {
  SimParams p;
  for (double ok : {0.0, 1.0001, 1.6, 50.0}) {
    p.tear_stretch = ok;
    EXPECT_NO_THROW(p.validate()) << ok;
  }
  for (double bad : {-1.0, 0.5, 1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    p.tear_stretch = bad;
    EXPECT_THROW(p.validate(), ParamError) << bad;
  }
}

// The shipped scene tears: springs break, the count agrees with the masks,
// the surface loses triangles, nothing becomes non-finite.
TEST(Tearing, TearSceneTearsVisibly) {
  test::Run run(test::shipped_scene("tear.json"));
  run.seconds(2.0);
  const int torn = run.state.torn_springs;
  std::printf("tear.json after 2 s: %d springs torn, %zu of %zu triangles intact\n", torn,
              intact_triangle_count(run.model, run.state), run.model.triangles.size());
  EXPECT_GT(torn, 0);
  EXPECT_EQ(dead_springs(run.model, run.state), torn);
  EXPECT_TRUE(all_finite(run.state));
  EXPECT_FALSE(check_stability(run.model, run.state).unstable);
  EXPECT_LT(intact_triangle_count(run.model, run.state), run.model.triangles.size());
  EXPECT_LT(count_faces(cloth_to_obj(run.model, run.state)), static_cast<int>(run.model.triangles.size()));
}

}  // namespace
}  // namespace clothsim
