// The explicit step's stability estimate against hand computation, against the
// dense linearised stiffness of a small grid, and against the step itself: a
// cloth just under the limit keeps a tiny perturbation tiny, one just over it
// amplifies the same perturbation until Provot holds it.
#include "clothsim/stability.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "clothsim/step.h"

namespace clothsim {
namespace {

ClothSpec square_cloth(int n) {
  ClothSpec spec;
  spec.num_width_points = spec.num_height_points = n;
  return spec;
}

TEST(Stability, SeedClothByHand) {
  // pinned2: 50 x 50 masses of 1 m x 1 m x 150 kg/m^2 / 2500 = 0.06 kg, ks 5000, dt 1/2700
  const ClothModel model = build_cloth_model(square_cloth(50));
  const SimParams params;
  const StabilityEstimate e = estimate_stability(model, params);
  const double spring = std::sqrt(5000.0 / 0.06) / 2700.0;  // 0.10692
  EXPECT_NEAR(e.spring_omega_dt, spring, 1e-12);
  // the fastest wave runs along the diagonal, phase t per step in x and y, the
  // masses moving along it: structural 2 (1 - cos t), the shear spring along
  // the wave 2 (1 - cos 2t), bending 2 (2 (1 - cos 2t)) / 2, so with c = cos t
  // lambda = 2 (1 - c) + 4 (1 - cos 2t) = 10 - 2c - 8c^2, largest at c = -1/8:
  // 81/8 ks / m, omega = 9 / (2 sqrt 2) sqrt(ks / m)
  EXPECT_NEAR(e.max_omega_dt, 9.0 / (2.0 * std::sqrt(2.0)) * spring, 1e-12);
  EXPECT_NEAR(e.limit, std::sqrt(2.0 * (2.0 - 0.002)), 1e-15);
  EXPECT_TRUE(e.stable());
  EXPECT_TRUE(stability_warning(e, params).empty());
}

TEST(Stability, FewerSpringTypesSlowTheFastestMode) {
  const ClothModel model = build_cloth_model(square_cloth(20));
  SimParams params;
  // no bending: the zig-zag along an axis, structural 4 + both shear 2 x 4 x 1/2: lambda 8
  params.enable_bending = false;
  StabilityEstimate e = estimate_stability(model, params);
  EXPECT_NEAR(e.max_omega_dt, 2.0 * std::sqrt(2.0) * e.spring_omega_dt, 1e-12);
  params.enable_shearing = false;  // a chain's zig-zag: lambda 4
  e = estimate_stability(model, params);
  EXPECT_NEAR(e.max_omega_dt, 2.0 * e.spring_omega_dt, 1e-12);
}

TEST(Stability, SeedMaterialAt400x400IsPastTheLimit) {
  // 0.9375 g masses: one spring's omega dt 0.855, the cloth's 2.72 > 2
  const ClothModel model = build_cloth_model(square_cloth(400));
  const SimParams params;
  const StabilityEstimate e = estimate_stability(model, params);
  EXPECT_NEAR(e.spring_omega_dt, std::sqrt(5000.0 / (150.0 / 160000.0)) / 2700.0, 1e-12);
  EXPECT_FALSE(e.stable());
  EXPECT_NEAR(e.load(), 9.0 / (2.0 * std::sqrt(2.0)) * e.spring_omega_dt / e.limit, 1e-12);
  EXPECT_GT(e.load(), 1.36);
  const std::string warning = stability_warning(e, params);
  EXPECT_NE(warning.find("past the explicit step's limit 2.00"), std::string::npos) << warning;
  const double ks = std::floor(ks_for_load(e, params, 0.9));
  EXPECT_NE(warning.find("ks <= " + std::to_string(static_cast<long>(ks)) + " N/m"), std::string::npos) << warning;
  EXPECT_NE(warning.find("simulation_steps >= " + std::to_string(simulation_steps_for_load(e, params, 0.9))),
            std::string::npos)
      << warning;
}

TEST(Stability, TheTwoPartsGiveTheWholeEstimate) {
  // the lattice's mode per unit stiffness, kept, then rescaled by other parameters
  const ClothModel model = build_cloth_model(square_cloth(30));
  SimParams params;
  const double unit = fastest_mode_per_stiffness(model, params);
  EXPECT_NEAR(unit, 81.0 / 8.0, 1e-12);
  params.ks = 1234.5;
  params.density = 80.0;
  params.damping = 0.7;
  params.simulation_steps = 17;
  const StabilityEstimate whole = estimate_stability(model, params), parts = estimate_stability(model, params, unit);
  EXPECT_EQ(parts.max_omega_dt, whole.max_omega_dt);
  EXPECT_EQ(parts.spring_omega_dt, whole.spring_omega_dt);
  EXPECT_EQ(parts.limit, whole.limit);
}

TEST(Stability, TheWaysOutReachTheLoadAskedFor) {
  const ClothModel model = build_cloth_model(square_cloth(400));
  SimParams params;
  const StabilityEstimate e = estimate_stability(model, params);
  SimParams softer = params;
  softer.ks = ks_for_load(e, params, 0.9);
  EXPECT_NEAR(estimate_stability(model, softer).load(), 0.9, 1e-12);
  SimParams finer = params;
  finer.simulation_steps = simulation_steps_for_load(e, params, 0.9);
  EXPECT_LE(estimate_stability(model, finer).load(), 0.9);
  finer.simulation_steps -= 1;  // the smallest such count
  EXPECT_GT(estimate_stability(model, finer).load(), 0.9);
}

// Largest eigenvalue of the finite grid's stiffness at rest over its mass:
// sum over springs of ks u u^T on each end's 3 x 3 block.
double dense_max_eigenvalue(const ClothModel& model, const SimParams& params) {
  const int dofs = 3 * model.particle_count;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(dofs, dofs);
  for (std::size_t s = 0; s < model.spring_count(); ++s) {
    if (!params.spring_type_enabled(static_cast<int>(model.spring_type[s]))) continue;
    const int a = model.spring_a[s], b = model.spring_b[s];
    const Eigen::Vector3d u = (model.rest_position[b] - model.rest_position[a]).normalized();
    const Eigen::Matrix3d block = params.ks * u * u.transpose();
    k.block<3, 3>(3 * a, 3 * a) += block;
    k.block<3, 3>(3 * b, 3 * b) += block;
    k.block<3, 3>(3 * a, 3 * b) -= block;
    k.block<3, 3>(3 * b, 3 * a) -= block;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff() / model.point_mass(params);
}

TEST(Stability, BoundsTheDenseStiffnessOfAFiniteGrid) {
  // a rectangle (spacing 0.2 m x 0.1 m): no closed form, so the lattice scan
  // is checked against the finite grid's own eigenvalues
  ClothSpec spec;
  spec.width = 2.2;
  spec.height = 1.1;
  spec.num_width_points = spec.num_height_points = 12;
  const ClothModel model = build_cloth_model(spec);
  for (bool bending : {true, false}) {
    SimParams params;
    params.enable_bending = bending;
    const StabilityEstimate e = estimate_stability(model, params);
    const double dense = std::sqrt(dense_max_eigenvalue(model, params)) * params.dt();
    EXPECT_LE(dense, e.max_omega_dt * (1 + 1e-9)) << "bending " << bending;
    EXPECT_GT(dense, 0.95 * e.max_omega_dt) << "bending " << bending;
  }
}

// Largest distance from rest after `steps` steps of a flat, weightless cloth
// whose masses start displaced in its plane by up to 1e-7 m.
double largest_drift(double load, int steps) {
  ClothSpec spec = square_cloth(24);
  const ClothModel model = build_cloth_model(spec);
  SimParams params;
  params.gravity = Vec3(0, 0, 0);
  params.self_collision = SelfCollisionMode::off;
  params.ks = ks_for_load(estimate_stability(model, params), params, load);
  ClothState state = model.initial_state();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-7, 1e-7);
  for (int i = 0; i < model.particle_count; ++i) {
    const Vec3 p = model.rest_position[i] + Vec3(jitter(rng), 0.0, jitter(rng));
    for (int axis = 0; axis < 3; ++axis) state.position[axis][i] = state.last_position[axis][i] = p[axis];
  }
  StepWorkspace ws(model);
  const Colliders none;
  double drift = 0;
  for (int k = 0; k < steps; ++k) {
    step(model, none, params, state, ws);
    for (int i = 0; i < model.particle_count; ++i)
      drift = std::max(drift, (state.get(i) - model.rest_position[i]).norm());
  }
  return drift;
}

TEST(Stability, JustUnderTheLimitAPerturbationStaysSmall) {
  EXPECT_LT(largest_drift(0.95, 3000), 1e-6);
}

TEST(Stability, JustOverTheLimitThePerturbationGrowsUntilProvotHoldsIt) {
  // 1e-7 m grows past a millimetre (a twentieth of the 0.0435 m spacing)
  EXPECT_GT(largest_drift(1.05, 3000), 1e-3);
}

}  // namespace
}  // namespace clothsim
