#include "clothsim/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace clothsim {
namespace {

constexpr double pi = 3.14159265358979323846;
// The coarse scan's wave numbers per half turn (pi / 180 apart), then zoom
// rounds around the best wave, each a tenth of the last step: the peak is
// smooth, so after five rounds lambda is exact to rounding.
constexpr int scan_steps = 180;
constexpr int zoom_rounds = 5;
constexpr int zoom_half_width = 10;

struct Direction {
  double ux, uy;  // unit vector of the spring in the cloth's plane
  int dx, dy;     // grid step
};

bool family_has_spring(const SpringFamily& fam) {
  return std::any_of(fam.exists.begin(), fam.exists.end(), [](double e) { return e != 0.0; });
}

// Largest eigenvalue of sum over springs of 2 (1 - cos(phase)) u u^T for the
// plane wave of wave numbers (a, b) per grid step: the stiffness per unit ks / m.
double wave_eigenvalue(const Direction* dirs, int count, double a, double b) {
  double xx = 0, xy = 0, yy = 0;
  for (int k = 0; k < count; ++k) {
    const Direction& d = dirs[k];
    const double w = 2.0 * (1.0 - std::cos(a * d.dx + b * d.dy));
    xx += w * d.ux * d.ux;
    xy += w * d.ux * d.uy;
    yy += w * d.uy * d.uy;
  }
  return 0.5 * (xx + yy) + std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
}

// The largest over all waves (a in [0, pi], b in [-pi, pi]: the wave (-a, -b) is the same).
double max_unit_eigenvalue(const Direction* dirs, int count) {
  double best = 0, best_a = 0, best_b = 0;
  auto try_wave = [&](double a, double b) {
    const double lambda = wave_eigenvalue(dirs, count, a, b);
    if (lambda > best) best = lambda, best_a = a, best_b = b;
  };
  double step = pi / scan_steps;
  for (int i = 0; i <= scan_steps; ++i)
    for (int j = -scan_steps; j <= scan_steps; ++j) try_wave(step * i, step * j);
  for (int round = 0; round < zoom_rounds; ++round) {
    const double a0 = best_a, b0 = best_b;
    step /= zoom_half_width;
    for (int i = -zoom_half_width; i <= zoom_half_width; ++i)
      for (int j = -zoom_half_width; j <= zoom_half_width; ++j) try_wave(a0 + step * i, b0 + step * j);
  }
  return best;
}

}  // namespace

double fastest_mode_per_stiffness(const ClothModel& model, const SimParams& params) {
  const int n = model.num_width_points, rows = model.num_height_points;
  const double step_u = n > 1 ? model.width / (n - 1) : 0.0;
  const double step_v = rows > 1 ? model.height / (rows - 1) : 0.0;
  Direction dirs[spring_family_count];
  int count = 0;
  for (const SpringFamily& fam : model.spring_families) {
    if (!params.spring_type_enabled(static_cast<int>(fam.type)) || !family_has_spring(fam)) continue;
    const double x = fam.dx * step_u, y = fam.dy * step_v;
    const double len = std::hypot(x, y);
    dirs[count++] = {x / len, y / len, fam.dx, fam.dy};
  }
  return max_unit_eigenvalue(dirs, count);
}

StabilityEstimate estimate_stability(const ClothModel& model, const SimParams& params,
                                     double fastest_mode_per_stiffness) {
  StabilityEstimate e;
  e.spring_omega_dt = params.dt() * std::sqrt(params.ks / model.point_mass(params));
  e.max_omega_dt = e.spring_omega_dt * std::sqrt(fastest_mode_per_stiffness);
  e.limit = std::sqrt(2.0 * (2.0 - params.damping / 100.0));
  return e;
}

StabilityEstimate estimate_stability(const ClothModel& model, const SimParams& params) {
  return estimate_stability(model, params, fastest_mode_per_stiffness(model, params));
}

double ks_for_load(const StabilityEstimate& estimate, const SimParams& params, double load) {
  if (estimate.max_omega_dt <= 0) return params.ks;
  const double ratio = load * estimate.limit / estimate.max_omega_dt;
  return params.ks * ratio * ratio;
}

int simulation_steps_for_load(const StabilityEstimate& estimate, const SimParams& params, double load) {
  const double needed = params.simulation_steps * estimate.max_omega_dt / (load * estimate.limit);
  return std::max(1, static_cast<int>(std::ceil(needed)));
}

std::string stability_warning(const StabilityEstimate& estimate, const SimParams& params) {
  // the limit is the explicit step's: the xpbd solver has none
  if (estimate.stable() || params.solver == Solver::xpbd) return {};
  const double load = advised_stability_load;
  char text[512];
  std::snprintf(text, sizeof text,
                "the fastest vibration's omega dt is %.2f, past the explicit step's limit %.2f "
                "(ks %.0f N/m, dt 1/%d s): its vibrations grow every step, the cloth jitters, held only by "
                "Provot, or blows up; "
                "stable at %.0f%% of the limit with ks <= %.0f N/m or simulation_steps >= %d "
                "(docs/stability.md)",
                estimate.max_omega_dt, estimate.limit, params.ks, params.frames_per_sec * params.simulation_steps,
                100 * load, std::floor(ks_for_load(estimate, params, load)), simulation_steps_for_load(estimate, params, load));
  return text;
}

}  // namespace clothsim
