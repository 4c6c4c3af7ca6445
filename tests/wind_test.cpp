// Wind (wind.h, the wind stage of step.cpp, the "wind" scene key): the force
// on one triangle by hand, the field's smoothness and determinism, zero wind
// is no wind bit for bit, and a pinned cloth in steady wind leans downwind.
#include "clothsim/wind.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "clothsim/cloth_metrics.h"
#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

void expect_vec_near(const Vec3& got, const Vec3& want, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << "component " << k;
}

// The right triangle (0,0,0) (1,0,0) (0,1,0): area 0.5, normal +z.
const Vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);

TEST(WindForce, FaceOnFlowIsPureDragByHand) {
  Wind w;  // rho 1.2, C_d 1, C_l 0.5
  // v = 10 along n: F = 1/2 rho C_d A |v|^2 = 0.5 * 1.2 * 1 * 0.5 * 100 = 30 N along v; no lift (sin = 0)
  expect_vec_near(triangle_aerodynamic_force(w, p0, p1, p2, Vec3(0, 0, 10)), Vec3(0, 0, 30), 1e-12);
}

TEST(WindForce, ObliqueFlowDragAndLiftByHand) {
  Wind w;
  const Vec3 v(0, 6, 8);  // |v| = 10, v.n = 8 (cos = 0.8, sin = 0.6)
  // drag 1/2 rho C_d A |v.n| v = 0.5 * 1.2 * 1 * 0.5 * 8 * (0, 6, 8) = 2.4 (0, 6, 8) = (0, 14.4, 19.2)
  // lift 1/2 rho C_l A (v.n)/|v| ((v.n) v - |v|^2 n) = 0.5 * 1.2 * 0.5 * 0.5 * 0.8 * ((0, 48, 64) - (0, 0,
  // 100))
  //      = 0.12 (0, 48, -36) = (0, 5.76, -4.32), across the flow: 6 * 5.76 - 8 * 4.32 = 0
  Wind drag_only = w, lift_only = w;
  drag_only.lift_coefficient = 0;
  lift_only.drag_coefficient = 0;
  expect_vec_near(triangle_aerodynamic_force(drag_only, p0, p1, p2, v), Vec3(0, 14.4, 19.2), 1e-12);
  const Vec3 lift = triangle_aerodynamic_force(lift_only, p0, p1, p2, v);
  expect_vec_near(lift, Vec3(0, 5.76, -4.32), 1e-12);
  EXPECT_NEAR(lift.dot(v), 0.0, 1e-12);
  // magnitude 1/2 rho C_l A |v|^2 cos sin = 0.15 * 100 * 0.48 = 7.2
  EXPECT_NEAR(lift.norm(), 7.2, 1e-12);
  expect_vec_near(triangle_aerodynamic_force(w, p0, p1, p2, v), Vec3(0, 20.16, 14.88), 1e-12);
}

TEST(WindForce, ScalesWithAreaDensityAndCoefficients) {
  Wind w;
  w.air_density = 2.4;
  w.drag_coefficient = 2.0;
  // twice the size in each direction: area 2; F = 0.5 * 2.4 * 2 * 2 * 100 = 480 N
  expect_vec_near(triangle_aerodynamic_force(w, 2 * p0, 2 * p1, 2 * p2, Vec3(0, 0, -10)), Vec3(0, 0, -480),
                  1e-9);
}

TEST(WindForce, TwoSidedZeroInPlaneAndOnDegenerateTriangles) {
  Wind w;
  const Vec3 v(3, -2, 5);
  // the winding (and so the sign of the normal) does not matter
  const Vec3 a = triangle_aerodynamic_force(w, p0, p1, p2, v),
             b = triangle_aerodynamic_force(w, p0, p2, p1, v);
  expect_vec_near(a, b, 1e-12);
  // flow along the surface, no flow, no area: no force
  EXPECT_EQ(triangle_aerodynamic_force(w, p0, p1, p2, Vec3(4, -1, 0)), Vec3::Zero());
  EXPECT_EQ(triangle_aerodynamic_force(w, p0, p1, p2, Vec3::Zero()), Vec3::Zero());
  EXPECT_EQ(triangle_aerodynamic_force(w, p0, p1, 2 * p1, v), Vec3::Zero());
  // the force never pushes against the flow: it takes energy out of the relative motion
  EXPECT_GT(a.dot(v), 0.0);
}

TEST(WindField, SteadyWindIsTheMeanFlowEverywhere) {
  Wind w;
  w.direction = Vec3(0, 0.6, 0.8);
  w.speed = 5;
  for (double t : {0.0, 0.37, 12.0})
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, -2, 3), Vec3(100, 4, -7)})
      EXPECT_EQ(wind_velocity(w, p, t), w.speed * w.direction);
}

TEST(WindField, WaveIsBoundedPeriodicAndCloseToSine) {
  for (int k = -400; k <= 400; ++k) {
    const double s = k / 100.0 + 0.003;
    EXPECT_LE(std::abs(wind_wave(s)), 1.0);
    EXPECT_NEAR(wind_wave(s), wind_wave(s + 1.0), 1e-12);
    EXPECT_NEAR(wind_wave(s), std::sin(2 * M_PI * s), 0.06);
  }
}

TEST(WindField, TurbulenceIsDeterministicSmoothAndAveragesToTheMeanFlow) {
  Wind w;
  w.direction = Vec3(1, 0, 0);
  w.speed = 10;
  w.turbulence = 0.3;
  w.length_scale = 0.5;
  w.time_scale = 1.0;
  const double gust = w.turbulence * w.speed;  // m/s, the largest deviation per component
  // the same arguments, the same bits
  const Vec3 p(0.3, 1.1, -0.2);
  EXPECT_EQ(wind_velocity(w, p, 1.25), wind_velocity(w, p, 1.25));
  // smooth: along a line in space and in time, no jump larger than the slope bound allows.
  // d wave/ds <= 8 and each wave vector is shorter than 1.6 cycles per length_scale, so
  // |du_k/dx| <= gust * 8 * 1.6 / length_scale, and in time the mean flow's advection adds speed.
  const double h = 1e-4;
  const double space_bound = gust * 8 * 1.6 / w.length_scale;
  const double time_bound = space_bound * w.speed + gust * 8 * 1.4 / w.time_scale;
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x(0.001 * k, 0.5, 0.2);
    const double t = 0.7;
    const Vec3 u = wind_velocity(w, x, t);
    EXPECT_LE((wind_velocity(w, x + Vec3(h, h, h) / std::sqrt(3.0), t) - u).lpNorm<Eigen::Infinity>(),
              space_bound * h * 1.0001);
    EXPECT_LE((wind_velocity(w, x, t + h) - u).lpNorm<Eigen::Infinity>(), time_bound * h * 1.0001);
    EXPECT_LE((u - Vec3(10, 0, 0)).lpNorm<Eigen::Infinity>(), gust + 1e-12);
    lo = std::min(lo, u.y());
    hi = std::max(hi, u.y());
  }
  // and it does vary: gusts of a good fraction of the allowed size over 2 m
  EXPECT_GT(hi - lo, 0.5 * gust);
  // the time average at one point is the mean flow
  Vec3 sum = Vec3::Zero();
  const int samples = 20000;
  for (int k = 0; k < samples; ++k) sum += wind_velocity(w, p, 0.01 * k);
  expect_vec_near(sum / samples, Vec3(10, 0, 0), 0.05 * gust);
}

// A vertical 1 m cloth hung from its top row, light enough for wind to move it.
constexpr const char* hanging_cloth = R"({
  "cloth": {"width": 1, "height": 1, "num_width_points": %d, "num_height_points": %d,
            "orientation": "vertical", "density": 10, "pinned": [%s]},
  "self_collision": false %s
})";

Scene hanging(int side, const std::string& wind_json) {
  std::string pins;
  for (int x = 0; x < side; ++x)
    pins += (x ? ", [" : "[") + std::to_string(x) + ", " + std::to_string(side - 1) + "]";
  char text[4096];
  std::snprintf(text, sizeof text, hanging_cloth, side, side, pins.c_str(), wind_json.c_str());
  return parse_scene(text, "inline hanging cloth");
}

ClothState run(const Scene& scene, double seconds, int threads, const ClothModel& model) {
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  const int frames = static_cast<int>(std::lround(seconds * scene.params.frames_per_sec));
  for (int f = 0; f < frames; ++f)
    simulate_steps(model, scene.colliders, scene.params, state, ws, scene.params.simulation_steps,
                   {.threads = threads});
  return state;
}

TEST(WindStep, ZeroWindIsBitIdenticalToNoWind) {
  // every wind field but speed set: the stage is skipped, nothing changes
  const Scene plain = hanging(40, "");
  const Scene calm = hanging(40, R"(, "wind": {"direction": [0, 0, 1], "speed": 0, "turbulence": 0.5,
                                     "drag_coefficient": 3, "lift_coefficient": 2})");
  const ClothModel model = build_cloth_model(plain.cloth);
  for (int threads : {1, 2}) {
    const ClothState a = run(plain, 0.5, threads, model), b = run(calm, 0.5, threads, model);
    EXPECT_TRUE(a == b) << threads << " threads";
    EXPECT_EQ(state_hash(a), state_hash(b));
  }
}

TEST(WindStep, PinnedClothInSteadyWindSettlesTiltedDownwind) {
  // 12 m/s along +z, across the cloth (which hangs in the x-y plane): wind
  // pressure 1/2 rho v^2 = 86 Pa against a weight of 10 * 9.8 = 98 Pa per m^2.
  // A rigid plate hinged at its top would settle where the torques balance,
  // tan(theta) = drag cos(theta) / (weight - lift cos(theta) sin(theta)) = 86.4 cos / (98 - 43.2 cos sin):
  // about 41 degrees, centroid 0.5 sin(41) = 0.33 m downwind and 0.12 m up. The cloth
  // curves instead (steepest near the pinned row, where the torque is largest): less.
  const Scene still = hanging(30, "");
  const Scene windy = hanging(30, R"(, "wind": {"direction": [0, 0, 1], "speed": 12})");
  const ClothModel model = build_cloth_model(still.cloth);
  const ClothState calm = run(still, 2.0, 1, model);
  const ClothState blown = run(windy, 2.0, 1, model);
  const ClothState blown_earlier = run(windy, 1.9, 1, model);
  const Vec3 shift = centroid(blown) - centroid(calm);
  const Vec3 drift = centroid(blown) - centroid(blown_earlier);
  std::printf(
      "steady 12 m/s wind, 2 s: centroid moved %.4f m downwind, %.4f m up, %.4f m sideways; "
      "last 0.1 s %.2e m\n",
      shift.z(), shift.y(), shift.x(), drift.norm());
  EXPECT_FALSE(check_stability(model, blown).unstable);
  // downwind by a clear amount (measured 0.255 m), up as it swings back (0.071 m), not sideways
  EXPECT_GT(shift.z(), 0.22);
  EXPECT_LT(shift.z(), 0.33);
  EXPECT_GT(shift.y(), 0.03);
  EXPECT_LT(std::abs(shift.x()), 1e-3);
  // settled: the centroid no longer moves
  EXPECT_LT(drift.norm(), 1e-3);
  // every free mass is downwind of where it hangs without wind, the bottom row most
  const int n = model.num_width_points;
  double top_row = 0, bottom_row = 0;
  for (int x = 0; x < n; ++x) {
    bottom_row += blown.get(model.index(x, 0)).z() - calm.get(model.index(x, 0)).z();
    top_row += blown.get(model.index(x, n - 2)).z() - calm.get(model.index(x, n - 2)).z();
  }
  EXPECT_GT(bottom_row / n, 1.5 * shift.z());  // measured 0.49 m
  EXPECT_GT(bottom_row, top_row);
}

TEST(WindStep, OneAndTwoThreadsGiveTheSameStateWithTurbulence) {
  const Scene windy = hanging(40, R"(, "wind": {"direction": [0.3, 0, 1], "speed": 8, "turbulence": 0.4})");
  const ClothModel model = build_cloth_model(windy.cloth);
  const ClothState one = run(windy, 0.5, 1, model), two = run(windy, 0.5, 2, model);
  EXPECT_EQ(state_hash(one), state_hash(two));
  EXPECT_TRUE(one == two);
  // and the wind did something
  EXPECT_NE(state_hash(one), state_hash(run(hanging(40, ""), 0.5, 1, model)));
}

TEST(WindStep, StageApiMatchesTheParallelStep) {
  const Scene windy = hanging(12, R"(, "wind": {"direction": [0, 0, 1], "speed": 6, "turbulence": 0.5})");
  const ClothModel model = build_cloth_model(windy.cloth);
  ClothState a = model.initial_state(), b = a;
  StepWorkspace wa(model), wb(model);
  for (int k = 0; k < 200; ++k) {
    step(model, windy.colliders, windy.params, a, wa);
    accumulate_wind_forces(model, windy.params, b, wb);
    accumulate_spring_forces(model, windy.params, b, wb);
    integrate_verlet(model, windy.params, b, wb);
    collide_objects(model, windy.colliders, b, wb);
    enforce_provot(model, b);
    b.time += windy.params.dt();
    ++b.step_count;
  }
  EXPECT_TRUE(a == b);
}

TEST(WindStep, WorkspaceKnowsTheTrianglesAroundEachMass) {
  const ClothModel model = build_cloth_model(hanging(5, "").cloth);
  const StepWorkspace ws(model);
  ASSERT_EQ(ws.vertex_triangle_start.size(), std::size_t(model.particle_count + 1));
  EXPECT_EQ(ws.vertex_triangle_start.back(), int(3 * model.triangles.size()));
  for (int i = 0; i < model.particle_count; ++i) {
    int prev = -1;
    for (int k = ws.vertex_triangle_start[i]; k < ws.vertex_triangle_start[i + 1]; ++k) {
      const int t = ws.vertex_triangles[k];
      EXPECT_GT(t, prev);  // increasing: the order the reference sums them
      prev = t;
      const auto& tri = model.triangles[t];
      EXPECT_TRUE(tri[0] == i || tri[1] == i || tri[2] == i);
    }
  }
  // a corner touches 1 or 2 triangles, an inner mass 6
  EXPECT_EQ(ws.vertex_triangle_start[model.index(2, 2) + 1] - ws.vertex_triangle_start[model.index(2, 2)], 6);
}

TEST(WindScene, KeysAreReadWithDefaults) {
  const Scene s = hanging(3, R"(, "wind": {"direction": [0, 0, 2], "speed": 7.5, "turbulence": 0.25,
                                 "length_scale": 0.8, "time_scale": 2, "air_density": 1.0,
                                 "drag_coefficient": 1.2, "lift_coefficient": 0.3})");
  EXPECT_EQ(s.params.wind.direction, Vec3(0, 0, 1));
  EXPECT_EQ(s.params.wind.speed, 7.5);
  EXPECT_EQ(s.params.wind.turbulence, 0.25);
  EXPECT_EQ(s.params.wind.length_scale, 0.8);
  EXPECT_EQ(s.params.wind.time_scale, 2.0);
  EXPECT_EQ(s.params.wind.air_density, 1.0);
  EXPECT_EQ(s.params.wind.drag_coefficient, 1.2);
  EXPECT_EQ(s.params.wind.lift_coefficient, 0.3);
  EXPECT_NO_THROW(s.params.validate());
  const Scene d = hanging(3, R"(, "wind": {"speed": 3})");
  EXPECT_EQ(d.params.wind.direction, Vec3(1, 0, 0));
  EXPECT_EQ(d.params.wind.turbulence, 0.0);
  EXPECT_EQ(d.params.wind.air_density, 1.2);
  EXPECT_FALSE(hanging(3, "").params.wind.enabled());
}

void expect_scene_error(const std::string& wind, const std::string& path, const std::string& message) {
  try {
    hanging(3, ", \"wind\": " + wind);
    ADD_FAILURE() << "no error for " << wind;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(message), std::string::npos) << what;
  }
}

TEST(WindScene, ErrorsNameTheJsonPath) {
  expect_scene_error(R"({"speed": -1})", "wind.speed", "expected a number in [0, 1000] (m/s), got -1");
  expect_scene_error(R"({"direction": [0, 0, 0]})", "wind.direction", "expected a non-zero vector");
  expect_scene_error(R"({"direction": [1, 0]})", "wind.direction", "expected an array of 3 numbers");
  expect_scene_error(R"({"turbulence": 1.5})", "wind.turbulence", "in [0, 1]");
  expect_scene_error(R"({"length_scale": 0})", "wind.length_scale", "expected a number > 0");
  expect_scene_error(R"({"gust": 1})", "wind.gust", "unknown key");
  expect_scene_error(R"(5)", "wind", "expected an object");
}

TEST(WindParams, ValidateNamesTheField) {
  auto refused = [](auto edit) {
    SimParams p;
    edit(p.wind);
    try {
      p.validate();
    } catch (const ParamError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused([](Wind& w) { w.speed = -1; }).find("wind.speed"), std::string::npos);
  EXPECT_NE(refused([](Wind& w) { w.direction = Vec3(1, 1, 0); }).find("wind.direction"), std::string::npos);
  EXPECT_NE(refused([](Wind& w) { w.turbulence = 2; }).find("wind.turbulence"), std::string::npos);
  EXPECT_NE(refused([](Wind& w) { w.time_scale = 0; }).find("wind.time_scale"), std::string::npos);
  EXPECT_NE(refused([](Wind& w) { w.drag_coefficient = NAN; }).find("wind.drag_coefficient"),
            std::string::npos);
  EXPECT_EQ(refused([](Wind&) {}), "");
}

}  // namespace
}  // namespace clothsim
