#include "clothsim/cloth_metrics.h"

#include <cmath>

#include "clothsim/tearing.h"

namespace clothsim {

Vec3 centroid(const ClothState& state) {
  Vec3 sum = Vec3::Zero();
  const int n = state.particle_count();
  for (int i = 0; i < n; ++i) sum += state.get(i);
  return n ? Vec3(sum / n) : sum;
}

Vec3 lowest_point(const ClothState& state) {
  int lowest = 0;
  for (int i = 1; i < state.particle_count(); ++i)
    if (state.position[1][i] < state.position[1][lowest]) lowest = i;
  return state.particle_count() ? state.get(lowest) : Vec3::Zero();
}

double max_stretch(const ClothModel& model, const ClothState& state) {
  double worst = 0.0;
  for (std::size_t s = 0; s < model.spring_count(); ++s) {
    const double rest = model.spring_rest_length[s];
    if (rest <= 0.0 || !is_spring_alive(model, state, s)) continue;  // a torn spring holds nothing
    const double len = (state.get(model.spring_a[s]) - state.get(model.spring_b[s])).norm();
    // NaN compares false: report it rather than hide it
    if (!(len / rest <= worst)) worst = len / rest;
  }
  return worst;
}

bool all_finite(const ClothState& state) {
  for (const Coords* c : {&state.position, &state.last_position})
    for (const auto& axis : *c)
      for (double v : axis)
        if (!std::isfinite(v)) return false;
  return std::isfinite(state.time);
}

double kinetic_energy(const ClothModel& model, const SimParams& params, const ClothState& state) {
  const double mass = model.point_mass(params), dt = params.dt();
  double sum = 0.0;
  for (int i = 0; i < state.particle_count(); ++i)
    sum += (state.get(i) - state.get_last(i)).squaredNorm();
  return 0.5 * mass * sum / (dt * dt);
}

}  // namespace clothsim
