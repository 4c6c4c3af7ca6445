#include "reference_step.h"

#include <cmath>
#include <unordered_map>

#include "clothsim/spatial_hash.h"
#include "clothsim/step.h"
#include "clothsim/tearing.h"
#include "clothsim/wind.h"

namespace clothsim::test {

ReferenceState reference_initial_state(const ClothModel& model) {
  return {model.rest_position, model.rest_position, 0.0, std::vector<bool>(model.spring_count(), true)};
}

namespace {

void self_collide_reference(const ClothModel& model, const SimParams& params, ReferenceState& s,
                            SelfCollisionOrder order) {
  const int n = model.particle_count;
  const Vec3 box = model.hash_box_size();
  // Box membership is fixed from the positions at the start of the stage.
  std::unordered_map<CellKey, std::vector<int>> boxes;
  for (int i = 0; i < n; ++i) boxes[cell_key(s.position[i], box)].push_back(i);
  const std::vector<Vec3> before = s.position;
  const std::vector<Vec3>& seen = order == SelfCollisionOrder::jacobi ? before : s.position;
  for (int i = 0; i < n; ++i) {
    if (model.pinned[i]) continue;
    Vec3 sum = Vec3::Zero();
    int touching = 0;
    for (int j : boxes[cell_key(before[i], box)]) {
      if (j == i) continue;
      const double dist = (seen[i] - seen[j]).norm();
      if (dist >= 2 * model.thickness || dist == 0.0) continue;
      sum += (seen[i] - seen[j]) * ((2 * model.thickness - dist) / dist);
      ++touching;
    }
    if (touching) s.position[i] += sum / touching / params.simulation_steps;
  }
}

}  // namespace

void reference_step(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                    ReferenceState& s, SelfCollisionOrder order) {
  const int n = model.particle_count;
  const double mass = model.point_mass(params), dt = params.dt();
  // wind: each triangle's aerodynamic force, a third to each of its masses
  std::vector<Vec3> wind(n, Vec3::Zero());
  if (params.wind.enabled()) {
    for (const auto& tri : model.triangles) {
      const Vec3 p0 = s.position[tri[0]], p1 = s.position[tri[1]], p2 = s.position[tri[2]];
      const Vec3 l0 = s.last_position[tri[0]], l1 = s.last_position[tri[1]], l2 = s.last_position[tri[2]];
      const Vec3 centroid = (p0 + p1 + p2) / 3.0;
      const Vec3 velocity = ((p0 - l0) + (p1 - l1) + (p2 - l2)) / (3.0 * dt);
      const Vec3 air = wind_velocity(params.wind, centroid, s.time);
      const Vec3 f = triangle_aerodynamic_force(params.wind, p0, p1, p2, air - velocity);
      for (int v : tri) wind[v] += f / 3.0;
    }
  }
  // forces
  std::vector<Vec3> force(n, mass * params.gravity);
  if (params.wind.enabled())
    for (int i = 0; i < n; ++i) force[i] = mass * params.gravity + wind[i];
  for (std::size_t k = 0; k < model.spring_count(); ++k) {
    if (!params.spring_type_enabled(static_cast<int>(model.spring_type[k])) || !s.spring_alive[k]) continue;
    const int a = model.spring_a[k], b = model.spring_b[k];
    const Vec3 ab = s.position[b] - s.position[a];
    const double len = std::sqrt(ab.x() * ab.x() + ab.y() * ab.y() + ab.z() * ab.z());
    const Vec3 f = params.ks * (len - model.spring_rest_length[k]) / len * ab;
    force[a] += f;
    force[b] -= f;
  }
  // damped Verlet
  for (int i = 0; i < n; ++i) {
    if (model.pinned[i]) continue;
    const Vec3 next = s.position[i] + (1 - params.damping / 100) * (s.position[i] - s.last_position[i]) +
                      force[i] * (dt * dt / mass);
    s.last_position[i] = s.position[i];
    s.position[i] = next;
  }
  if (params.self_collision != SelfCollisionMode::off) self_collide_reference(model, params, s, order);
  for (int i = 0; i < n; ++i)
    if (!model.pinned[i]) s.position[i] = collide_all(colliders, s.position[i], s.last_position[i]);
  if (params.tearing()) {
    for (std::size_t k = 0; k < model.spring_count(); ++k) {
      const Vec3 ab = s.position[model.spring_b[k]] - s.position[model.spring_a[k]];
      if (past_tear_limit(ab.x(), ab.y(), ab.z(), model.spring_rest_length[k], params.tear_stretch))
        s.spring_alive[k] = false;
    }
  }
  // Provot, in spring-list order, over the intact springs
  for (std::size_t k = 0; k < model.spring_count(); ++k) {
    if (!s.spring_alive[k]) continue;
    const int a = model.spring_a[k], b = model.spring_b[k];
    provot_correct(s.position[a], model.pinned[a], s.position[b], model.pinned[b], model.spring_rest_length[k]);
  }
  s.time += dt;
}

}  // namespace clothsim::test
