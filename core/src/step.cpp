#include "clothsim/step.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace clothsim {
namespace {

// Grids smaller than this run on one thread: forking costs more than it saves.
constexpr int parallel_threshold = 1024;

int thread_count(const StepWorkspace& ws) { return ws.threads > 0 ? ws.threads : omp_get_max_threads(); }

// Adds the seconds `fn` takes to `slot`.
template <class Fn>
void timed(double& slot, Fn&& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  slot += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::ptrdiff_t max_family_offset(const ClothModel& model) {
  std::ptrdiff_t m = 0;
  for (const SpringFamily& f : model.spring_families) m = std::max(m, f.offset);
  return m;
}

}  // namespace

StepWorkspace::StepWorkspace(const ClothModel& model) {
  // Padded by the largest offset so the gather can read slot p + offset
  // without a bounds test: the padding stays zero.
  const std::size_t padded = model.particle_count + max_family_offset(model);
  for (Coords& force : family_force)
    for (auto& axis : force) axis.assign(padded, 0.0);
  for (auto& axis : correction) axis.assign(model.particle_count, 0.0);
  hash.reserve(model.particle_count);
}

void accumulate_spring_forces(const ClothModel& model, const SimParams& params,
                              const ClothState& state, StepWorkspace& ws) {
  const int n = model.particle_count;
  const double* x = state.position[0].data();
  const double* y = state.position[1].data();
  const double* z = state.position[2].data();
  for (int f = 0; f < spring_family_count; ++f) {
    const SpringFamily& fam = model.spring_families[f];
    if (!params.spring_type_enabled(static_cast<int>(fam.type))) continue;
    const std::ptrdiff_t off = fam.offset;
    const double* rest = fam.rest_length.data();
    const double* exists = fam.exists.data();
    double* fx = ws.family_force[f][0].data();
    double* fy = ws.family_force[f][1].data();
    double* fz = ws.family_force[f][2].data();
    const double ks = params.ks;
    // Hooke: F_a = ks (|pb - pa| - l) (pb - pa) / |pb - pa|, and F_b = -F_a.
#pragma omp parallel for simd num_threads(thread_count(ws)) if (n >= parallel_threshold) schedule(static)
    for (std::ptrdiff_t a = off; a < n; ++a) {
      const double dx = x[a - off] - x[a], dy = y[a - off] - y[a], dz = z[a - off] - z[a];
      const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double s = len > 0.0 ? exists[a] * ks * (len - rest[a]) / len : 0.0;
      fx[a] = s * dx;
      fy[a] = s * dy;
      fz[a] = s * dz;
    }
  }
}

void integrate_verlet(const ClothModel& model, const SimParams& params, ClothState& state,
                      StepWorkspace& ws) {
  const int n = model.particle_count;
  const double mass = model.point_mass(params);
  const double dt = params.dt();
  const double keep = 1.0 - params.damping / 100.0;
  const double dt2_over_m = dt * dt / mass;
  const double* free_weight = model.free_weight.data();
  // The enabled families, gathered once so the particle loop stays branch-free.
  const double* fam_force[spring_family_count];
  std::ptrdiff_t fam_offset[spring_family_count];
  for (int axis = 0; axis < 3; ++axis) {
    int families = 0;
    for (int f = 0; f < spring_family_count; ++f) {
      const SpringFamily& fam = model.spring_families[f];
      if (!params.spring_type_enabled(static_cast<int>(fam.type))) continue;
      fam_force[families] = ws.family_force[f][axis].data();
      fam_offset[families++] = fam.offset;
    }
    const double external = mass * params.gravity[axis];  // N, F = m a
    const double* cur = state.position[axis].data();
    double* next = state.last_position[axis].data();  // overwritten in place, then swapped
    // x(t+dt) = x(t) + (1 - d/100) (x(t) - x(t-dt)) + F/m dt^2; pinned masses stay.
#pragma omp parallel for simd num_threads(thread_count(ws)) if (n >= parallel_threshold) schedule(static)
    for (int p = 0; p < n; ++p) {
      double force = external;
      // as end a of each family's spring at slot p, then end b of the one at p + offset:
      // the order the flat spring list visits them, so sums round the same way
      for (int k = 0; k < families; ++k) {
        force += fam_force[k][p];
        force -= fam_force[k][p + fam_offset[k]];
      }
      const double w = free_weight[p];
      next[p] = cur[p] + w * keep * (cur[p] - next[p]) + w * force * dt2_over_m;
    }
    std::swap(state.position[axis], state.last_position[axis]);
  }
}

Vec3 self_collision_push(const Vec3& pi, const Vec3& pj, double thickness) {
  const Vec3 d = pi - pj;
  const double dist2 = d.squaredNorm();
  const double min_dist = 2.0 * thickness;
  if (dist2 >= min_dist * min_dist || dist2 == 0.0) return Vec3::Zero();
  const double dist = std::sqrt(dist2);
  return d * ((min_dist - dist) / dist);
}

void self_collide(const ClothModel& model, const SimParams& params, ClothState& state,
                  StepWorkspace& ws) {
  if (params.self_collision == SelfCollisionMode::off) return;
  const int n = model.particle_count;
  ws.hash.build(state.position, model.hash_box_size());
  const double min_dist2 = 4.0 * model.thickness * model.thickness;
  const double steps = params.simulation_steps;
  // Every correction is computed from the positions before any is applied
  // (Jacobi), so the result does not depend on the order of the masses.
#pragma omp parallel for num_threads(thread_count(ws)) if (n >= parallel_threshold) schedule(static)
  for (int i = 0; i < n; ++i) {
    Vec3 sum = Vec3::Zero();
    int touching = 0;
    if (!model.pinned[i]) {
      const Vec3 pi = state.get(i);
      ws.hash.for_each_neighbour(i, [&](int j) {
        const Vec3 pj = state.get(j);
        const double dist2 = (pi - pj).squaredNorm();
        if (dist2 >= min_dist2 || dist2 == 0.0) return;
        sum += self_collision_push(pi, pj, model.thickness);
        ++touching;
      });
    }
    const Vec3 corr = touching ? Vec3(sum / touching / steps) : Vec3::Zero();
    for (int axis = 0; axis < 3; ++axis) ws.correction[axis][i] = corr[axis];
  }
  for (int axis = 0; axis < 3; ++axis) {
    double* p = state.position[axis].data();
    const double* c = ws.correction[axis].data();
#pragma omp simd
    for (int i = 0; i < n; ++i) p[i] += c[i];
  }
}

void collide_objects(const ClothModel& model, const Colliders& colliders, ClothState& state,
                     const StepWorkspace& ws) {
  if (colliders.empty()) return;
  const int n = model.particle_count;
#pragma omp parallel for num_threads(thread_count(ws)) if (n >= parallel_threshold) schedule(static)
  for (int i = 0; i < n; ++i) {
    if (model.pinned[i]) continue;
    state.set(i, collide_all(colliders, state.get(i), state.get_last(i)));
  }
}

void provot_correct(Vec3& pa, bool a_pinned, Vec3& pb, bool b_pinned, double rest_length) {
  const double max_len = 1.1 * rest_length;
  const Vec3 ab = pb - pa;
  const double len2 = ab.squaredNorm();
  if (len2 <= max_len * max_len || (a_pinned && b_pinned)) return;
  const double len = std::sqrt(len2);
  const Vec3 excess = ab * ((len - max_len) / len);  // pulls a toward b by this much in total
  if (a_pinned) {
    pb -= excess;
  } else if (b_pinned) {
    pa += excess;
  } else {
    pa += 0.5 * excess;
    pb -= 0.5 * excess;
  }
}

void enforce_provot(const ClothModel& model, ClothState& state) {
  // Sequential in spring order (Gauss-Seidel), as the original: each
  // correction sees the ones before it. Every spring, enabled or not.
  for (const SpringFamily& fam : model.spring_families) {
    const std::ptrdiff_t off = fam.offset;
    for (std::ptrdiff_t a = off; a < model.particle_count; ++a) {
      if (fam.exists[a] == 0.0) continue;
      const std::ptrdiff_t b = a - off;
      const double dx = state.position[0][b] - state.position[0][a];
      const double dy = state.position[1][b] - state.position[1][a];
      const double dz = state.position[2][b] - state.position[2][a];
      const double max_len = 1.1 * fam.rest_length[a];
      if (dx * dx + dy * dy + dz * dz <= max_len * max_len) continue;
      Vec3 pa = state.get(static_cast<int>(a)), pb = state.get(static_cast<int>(b));
      provot_correct(pa, model.pinned[a], pb, model.pinned[b], fam.rest_length[a]);
      state.set(static_cast<int>(a), pa);
      state.set(static_cast<int>(b), pb);
    }
  }
}

Instability check_stability(const ClothModel& model, const ClothState& state) {
  const double limit = std::max(model.width, model.height);
  for (int i = 0; i < model.particle_count; ++i) {
    const Vec3 p = state.get(i);
    Instability bad{true, state.step_count, i, ""};
    if (!p.allFinite()) {
      bad.reason = "mass " + std::to_string(i) + " has a non-finite position";
      return bad;
    }
    const double moved = (p - state.get_last(i)).norm();
    if (!(moved <= limit)) {
      bad.reason = "mass " + std::to_string(i) + " moved " + std::to_string(moved) +
                   " m in one step, more than the cloth's size (" + std::to_string(limit) + " m)";
      return bad;
    }
  }
  return {};
}

void step(const ClothModel& model, const Colliders& colliders, const SimParams& params,
          ClothState& state, StepWorkspace& ws) {
  StepProfile& prof = ws.profile;
  // forces: external and springs
  timed(prof.forces, [&] { accumulate_spring_forces(model, params, state, ws); });
  // damped Verlet: new position, last position
  timed(prof.integrate, [&] { integrate_verlet(model, params, state, ws); });
  // keep masses of the cloth apart
  timed(prof.self_collision, [&] { self_collide(model, params, state, ws); });
  // push masses out of spheres and back over planes
  timed(prof.colliders, [&] { collide_objects(model, colliders, state, ws); });
  // no spring longer than 1.1 rest length
  timed(prof.provot, [&] { enforce_provot(model, state); });
  state.time += params.dt();
  ++state.step_count;
  ++prof.steps;
}

}  // namespace clothsim
