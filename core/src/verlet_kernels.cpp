// The verlet solver's stage kernels (verlet_kernels.h): each reads like the
// assignment's loop over its range.
#include "verlet_kernels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "clothsim/tearing.h"
#include "clothsim/wind.h"
#include "fused_forces.h"
#include "step_formulas.h"

CLOTHSIM_SIMD_BEGIN
namespace verlet_solver {
namespace {

using Clock = std::chrono::steady_clock;

// One family's forces over slots [begin, end), stored per slot (the force on end a).
void family_forces(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                   std::ptrdiff_t off, const double* __restrict rest, const float* __restrict alive,
                   double ks, double* __restrict fx, double* __restrict fy, double* __restrict fz, int begin,
                   int end) {
  for (int a = begin; a < end; ++a) {
    const Force3T<double> f = spring_force(x, y, z, a, off, rest, alive, ks);
    fx[a] = f.x;
    fy[a] = f.y;
    fz[a] = f.z;
  }
}

}  // namespace

int enabled_max_offset(const ClothModel& model, const SimParams& params) {
  std::ptrdiff_t m = 0;
  for (const SpringFamily& f : model.spring_families)
    if (params.spring_type_enabled(static_cast<int>(f.type))) m = std::max(m, f.offset);
  return static_cast<int>(m);
}

void spring_forces(const StepContext& c, Range r) {
  const ClothModel& model = c.model;
  const SimParams& params = c.params;
  const ClothState& state = c.state;
  for (int f = 0; f < spring_family_count; ++f) {
    const SpringFamily& fam = model.spring_families[f];
    if (!params.spring_type_enabled(static_cast<int>(fam.type))) continue;
    Coords& force = c.ws.family_force[f];
    family_forces(state.position[0].data(), state.position[1].data(), state.position[2].data(), fam.offset,
                  fam.rest_length.data(), state.spring_alive[f].data(), params.ks, force[0].data(), force[1].data(),
                  force[2].data(), std::max(r.begin, static_cast<int>(fam.offset)), r.end);
  }
}

// Air velocity at the centroid at the step's start time, triangle velocity
// the mean of its masses' (x - last) / dt.
void wind_triangle_forces(const StepContext& c, Range tris) {
  const ClothModel& model = c.model;
  const SimParams& params = c.params;
  const ClothState& state = c.state;
  const double dt = params.dt();
  for (int t = tris.begin; t < tris.end; ++t) {
    const auto& tri = model.triangles[t];
    const Vec3 p0 = state.get(tri[0]), p1 = state.get(tri[1]), p2 = state.get(tri[2]);
    const Vec3 l0 = state.get_last(tri[0]), l1 = state.get_last(tri[1]), l2 = state.get_last(tri[2]);
    const Vec3 centroid = (p0 + p1 + p2) / 3.0;
    const Vec3 velocity = ((p0 - l0) + (p1 - l1) + (p2 - l2)) / (3.0 * dt);
    const Vec3 air = wind_velocity(params.wind, centroid, state.time);
    // a torn triangle is a hole: no cloth there for the air to push
    const bool torn = params.tearing() && !triangle_intact(model, state, t);
    const Vec3 third = torn ? Vec3::Zero() : Vec3(triangle_aerodynamic_force(params.wind, p0, p1, p2, air - velocity) / 3.0);
    for (int axis = 0; axis < 3; ++axis) c.ws.triangle_wind_force[axis][t] = third[axis];
  }
}

// In increasing triangle order.
void gather_wind_forces(const StepContext& c, Range r) {
  const StepWorkspace& ws = c.ws;
  const int* start = ws.vertex_triangle_start.data();
  const int* around = ws.vertex_triangles.data();
  for (int axis = 0; axis < 3; ++axis) {
    const double* __restrict tri = ws.triangle_wind_force[axis].data();
    double* __restrict out = c.ws.wind_force[axis].data();
    for (int p = r.begin; p < r.end; ++p) {
      double sum = 0.0;
      for (int k = start[p]; k < start[p + 1]; ++k) sum += tri[around[k]];
      out[p] = sum;
    }
  }
}

namespace {

// force[q] += as_a[q], then -= as_b[q]: a family's springs seen from their end a and end b.
// Its own function: inlined into verlet's family loop GCC vectorises it with gathers (3x slower).
[[gnu::noinline]] void add_spring_ends(double* __restrict force, const double* __restrict as_a,
                                       const double* __restrict as_b, int len) {
  for (int q = 0; q < len; ++q) force[q] = (force[q] + as_a[q]) - as_b[q];
}

// verlet()'s sums and update in one pass for the usual case, all six
// families on: each mass's force stays in a register instead of being stored
// and reloaded once per family. The same operations in the same order, so
// the same bits. Six named pointers, not an array: GCC turns an array of
// pointers into gathers.
template <bool with_wind>
[[gnu::noinline]] void verlet_six_families(const double* const* fam_force, const std::ptrdiff_t* fam_offset,
                                           double external, const double* __restrict wind,
                                           const double* __restrict cur, double* __restrict next,
                                           const double* __restrict free_weight, double keep, double dt2_over_m,
                                           int begin, int end) {
  const double *__restrict a0 = fam_force[0], *__restrict b0 = fam_force[0] + fam_offset[0];
  const double *__restrict a1 = fam_force[1], *__restrict b1 = fam_force[1] + fam_offset[1];
  const double *__restrict a2 = fam_force[2], *__restrict b2 = fam_force[2] + fam_offset[2];
  const double *__restrict a3 = fam_force[3], *__restrict b3 = fam_force[3] + fam_offset[3];
  const double *__restrict a4 = fam_force[4], *__restrict b4 = fam_force[4] + fam_offset[4];
  const double *__restrict a5 = fam_force[5], *__restrict b5 = fam_force[5] + fam_offset[5];
  for (int p = begin; p < end; ++p) {
    double force = with_wind ? external + wind[p] : external;
    force = (force + a0[p]) - b0[p];
    force = (force + a1[p]) - b1[p];
    force = (force + a2[p]) - b2[p];
    force = (force + a3[p]) - b3[p];
    force = (force + a4[p]) - b4[p];
    force = (force + a5[p]) - b5[p];
    const double w = free_weight[p];
    next[p] = verlet_position(cur[p], next[p], w, keep, force, dt2_over_m);
  }
}

}  // namespace

// x(t+dt) = x(t) + (1 - d/100) (x(t) - x(t-dt)) + F/m dt^2; pinned masses stay.
void verlet(const StepContext& c, Range r) {
  const ClothModel& model = c.model;
  const SimParams& params = c.params;
  ClothState& state = c.state;
  const StepWorkspace& ws = c.ws;
  const double mass = model.point_mass(params);
  const double dt = params.dt();
  const double keep = 1.0 - params.damping / 100.0;
  const double dt2_over_m = dt * dt / mass;
  const double* __restrict free_weight = model.free_weight.data();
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
    // wind adds its force only when on: with it off the sums are the same as without it
    const double* __restrict wind = params.wind.enabled() ? ws.wind_force[axis].data() : nullptr;
    const double* __restrict cur = state.position[axis].data();
    double* __restrict next = state.last_position[axis].data();
    if (families == spring_family_count) {
      if (wind)
        verlet_six_families<true>(fam_force, fam_offset, external, wind, cur, next, free_weight, keep, dt2_over_m,
                                  r.begin, r.end);
      else
        verlet_six_families<false>(fam_force, fam_offset, external, wind, cur, next, free_weight, keep, dt2_over_m,
                                   r.begin, r.end);
      continue;
    }
    // In blocks that stay in L1, so each loop below is a plain vectorised sweep.
    constexpr int block = 512;
    for (int start = r.begin; start < r.end; start += block) {
      const int len = std::min(block, r.end - start);
      double force[block];
      if (wind)
        for (int q = 0; q < len; ++q) force[q] = external + wind[start + q];
      else
        for (int q = 0; q < len; ++q) force[q] = external;
      // as end a of each family's spring at slot p, then end b of the one at p + offset:
      // the order the flat spring list visits them, so sums round the same way
      for (int k = 0; k < families; ++k)
        add_spring_ends(force, fam_force[k] + start, fam_force[k] + start + fam_offset[k], len);
      for (int q = 0; q < len; ++q) {
        const int p = start + q;
        const double w = free_weight[p];
        next[p] = verlet_position(cur[p], next[p], w, keep, force[q], dt2_over_m);
      }
    }
  }
}

// A block's masses gather the forces of slots up to `lead` past them, so each
// block first computes the slots it lacks; slots past r.end are another
// range's, computed before.
double forces_then_verlet(const StepContext& c, Range r, int computed_end, int lead, bool timed) {
  constexpr int block = 256;  // masses: their forces, 6 families x 3 axes, fit in L1
  double force_seconds = 0.0;
  for (int start = r.begin; start < r.end; start += block) {
    const int stop = std::min(start + block, r.end);
    const int needed_end = std::min(stop + lead, r.end);
    if (needed_end > computed_end) {
      Clock::time_point mark = timed ? Clock::now() : Clock::time_point{};
      spring_forces(c, {computed_end, needed_end});
      if (timed) force_seconds += std::chrono::duration<double>(Clock::now() - mark).count();
      computed_end = needed_end;
    }
    verlet(c, {start, stop});
  }
  return force_seconds;
}

// The masses within `lead` of either end of the cloth through the stored
// forces (their springs leave the cloth), the rest with
// forces_verlet_carried() in whole vectors (fused_forces.h) and
// forces_verlet_twice() for the few it leaves.
void forces_and_verlet_fused(const StepContext& c, Range r, int lead) {
  const ClothModel& model = c.model;
  const SimParams& params = c.params;
  ClothState& state = c.state;
  const StepWorkspace& ws = c.ws;
  const int n = model.particle_count;
  const Range head = {r.begin, std::min(r.end, lead)}, tail = {std::max(r.begin, n - lead), r.end};
  for (const Range& edge : {head, tail}) {
    if (edge.begin >= edge.end) continue;
    spring_forces(c, {edge.begin, std::min(edge.end + lead, n)});
    verlet(c, edge);
  }
  const int begin = std::max(r.begin, lead), end = std::min(r.end, n - lead);
  if (begin >= end) return;
  const double mass = model.point_mass(params), dt = params.dt();
  FusedInputs in{};
  in.x = state.position[0].data(), in.y = state.position[1].data(), in.z = state.position[2].data();
  in.next_x = state.last_position[0].data(), in.next_y = state.last_position[1].data(),
  in.next_z = state.last_position[2].data();
  const bool wind = params.wind.enabled();
  if (wind) in.wind_x = ws.wind_force[0].data(), in.wind_y = ws.wind_force[1].data(), in.wind_z = ws.wind_force[2].data();
  in.free_weight = model.free_weight.data();
  for (int f = 0; f < spring_family_count; ++f) {
    in.rest[f] = model.spring_families[f].rest_length.data();
    in.alive[f] = state.spring_alive[f].data();
    in.offset[f] = model.spring_families[f].offset;
  }
  in.ks = params.ks;
  in.keep = 1.0 - params.damping / 100.0;
  in.dt2_over_m = dt * dt / mass;
  for (int axis = 0; axis < 3; ++axis) in.external[axis] = mass * params.gravity[axis];
  // whole vectors, whose row springs one vector ahead still lie inside the cloth
  const int carried_end =
      carries_row_springs(model) ? begin + std::max(0, std::min(end, n - lead - lane_count) - begin) / lane_count * lane_count
                                 : begin;
  if (carried_end > begin) forces_verlet_carried(in, begin, carried_end);
  forces_verlet_twice(in, carried_end, end);
}

void swap_positions(ClothState& state) {
  for (int axis = 0; axis < 3; ++axis) std::swap(state.position[axis], state.last_position[axis]);
}

namespace {

// A static plane or sphere first picks, 64 masses at a time in a vectorised
// pass, the masses it may touch; only those go through its response. The pick
// is conservative (a margin far above rounding), and the response returns a
// mass it does not touch unchanged, so the result is the same bit for bit.
struct MayTouchPlane {
  const Plane& plane;
  bool operator()(double x, double y, double z, double lx, double ly, double lz) const {
    const Vec3& q = plane.point;
    const Vec3& n = plane.normal;
    const double dx = x - q.x(), dy = y - q.y(), dz = z - q.z();
    const double ex = lx - q.x(), ey = ly - q.y(), ez = lz - q.z();
    const double now = dx * n.x() + dy * n.y() + dz * n.z(), before = ex * n.x() + ey * n.y() + ez * n.z();
    const double tol_now = 1e-12 * (std::abs(dx) + std::abs(dy) + std::abs(dz));
    const double tol_before = 1e-12 * (std::abs(ex) + std::abs(ey) + std::abs(ez));
    // surely on one side both times: the response leaves it alone (NaN falls through to it)
    const bool same_side = ((now > tol_now) & (before > tol_before)) | ((now < -tol_now) & (before < -tol_before));
    return !same_side;
  }
};

struct MayTouchSphere {
  const Sphere& sphere;
  bool operator()(double x, double y, double z, double, double, double) const {
    const double dx = x - sphere.origin.x(), dy = y - sphere.origin.y(), dz = z - sphere.origin.z();
    return !(dx * dx + dy * dy + dz * dz > sphere.radius * sphere.radius * (1.0 + 1e-12));
  }
};

template <class Shape, class MayTouch>
void collide_static_range(const ClothModel& model, const Shape& shape, Friction friction, MayTouch may_touch,
                          ClothState& state, Range r) {
  constexpr int chunk = 64;
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  const double *lx = state.last_position[0].data(), *ly = state.last_position[1].data(),
               *lz = state.last_position[2].data();
  for (int start = r.begin; start < r.end; start += chunk) {
    const int len = std::min(chunk, r.end - start);
    std::uint8_t touch[chunk];
    for (int q = 0; q < len; ++q) {
      const int i = start + q;
      // & on ints, not &&: no branch, so the loop vectorises
      touch[q] = static_cast<int>(may_touch(x[i], y[i], z[i], lx[i], ly[i], lz[i])) & static_cast<int>(!model.pinned[i]);
    }
    for (int q = 0; q < len; ++q)
      if (touch[q])
        state.set(start + q, collide_shape(shape, state.get(start + q), state.get_last(start + q), friction));
  }
}

}  // namespace

// Each collider sweeps the range in turn (masses are independent, so this is
// collide_all per mass with the loops swapped): the shape is made ready for
// the step [t0, t1] once per sweep (its pose, when it moves), and a sweep is
// one shape's loop.
void collide_range(const ClothModel& model, const Colliders& colliders, ClothState& state, double t0,
                   double t1, Range r, const SimParams* per_step) {
  for_each_collider(colliders, [&](const auto& shape) {
    using Shape = std::decay_t<decltype(shape)>;
    const Friction friction =
        per_step ? Friction{per_step->friction_per_step(shape.friction), true} : Friction{shape.friction};
    if constexpr (std::is_same_v<Shape, Plane>) {
      if (!shape.motion.moves())
        return collide_static_range(model, shape, friction, MayTouchPlane{shape}, state, r);
    } else if constexpr (std::is_same_v<Shape, Sphere>) {
      if (!shape.motion.moves())
        return collide_static_range(model, shape, friction, MayTouchSphere{shape}, state, r);
    }
    const ShapeInStep ready(shape, t0, t1);
    for (int i = r.begin; i < r.end; ++i) {
      if (model.pinned[i]) continue;
      state.set(i, ready.collide(state.get(i), state.get_last(i), friction));
    }
  });
}

}  // namespace verlet_solver
CLOTHSIM_SIMD_END
