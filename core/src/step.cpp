// The time step. Each stage is a kernel over a range of masses (or of hash
// buckets) that reads like the assignment's loop; simulate_steps() runs the
// kernels inside one OpenMP parallel region, each thread on its own range,
// with a barrier wherever a stage reads what another thread wrote.
#include "clothsim/step.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>

#include "clothsim/spin_barrier.h"
#include "clothsim/tearing.h"
#include "clothsim/wind.h"
#include "fused_forces.h"
#include "point_self_collision.h"
#include "provot.h"
#include "simd_target.h"
#include "step_formulas.h"

CLOTHSIM_SIMD_BEGIN
namespace {

// Grids smaller than this sweep Provot's families along rows on one thread
// too, when calm: the barriers between families cost more than the second
// thread saves.
constexpr int shared_rows_threshold = 10000;

// Grids smaller than this run on one thread: the barriers cost more than they save.
constexpr int parallel_threshold = 1024;
// With the thread count left to the stepper (StepWorkspace::threads = 0), grids
// smaller than this run on one thread: on the 2-core machine of
// docs/performance.md two threads were slower at 50 x 50 and 100 x 100 (each
// step's positions move between the cores' caches) and faster at 200 x 200.
constexpr int auto_parallel_threshold = 20000;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point& mark) {
  const auto now = Clock::now();
  const double s = std::chrono::duration<double>(now - mark).count();
  mark = now;
  return s;
}

[[maybe_unused]] std::ptrdiff_t max_family_offset(const ClothModel& model) {  // (the workspace's)
  std::ptrdiff_t m = 0;
  for (const SpringFamily& f : model.spring_families) m = std::max(m, f.offset);
  return m;
}

// How far past a mass the slots reach whose springs end on it (b = a - offset).
std::ptrdiff_t enabled_max_offset(const ClothModel& model, const SimParams& params) {
  std::ptrdiff_t m = 0;
  for (const SpringFamily& f : model.spring_families)
    if (params.spring_type_enabled(static_cast<int>(f.type))) m = std::max(m, f.offset);
  return m;
}

struct Range {
  int begin, end;
};

// Thread t's share of [0, n), cut at multiples of 8 doubles (one cache line).
Range share(int n, int t, int threads) {
  auto cut = [&](int k) { return k == threads ? n : std::min(n, (int)((long long)n * k / threads) & ~7); };
  return {cut(t), cut(t + 1)};
}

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

void spring_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                   StepWorkspace& ws, Range r) {
  for (int f = 0; f < spring_family_count; ++f) {
    const SpringFamily& fam = model.spring_families[f];
    if (!params.spring_type_enabled(static_cast<int>(fam.type))) continue;
    Coords& force = ws.family_force[f];
    family_forces(state.position[0].data(), state.position[1].data(), state.position[2].data(), fam.offset,
                  fam.rest_length.data(), state.spring_alive[f].data(), params.ks, force[0].data(), force[1].data(),
                  force[2].data(), std::max(r.begin, static_cast<int>(fam.offset)), r.end);
  }
}

// Aerodynamic force of each triangle in [begin, end) (wind.h), a third of it
// stored per triangle: air velocity at the centroid at the step's start time,
// triangle velocity the mean of its masses' (x - last) / dt.
void wind_triangle_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                          StepWorkspace& ws, Range tris) {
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
    for (int axis = 0; axis < 3; ++axis) ws.triangle_wind_force[axis][t] = third[axis];
  }
}

// Each mass in r sums the thirds of its triangles, in increasing triangle order.
void gather_wind_forces(StepWorkspace& ws, Range r) {
  const int* start = ws.vertex_triangle_start.data();
  const int* around = ws.vertex_triangles.data();
  for (int axis = 0; axis < 3; ++axis) {
    const double* __restrict tri = ws.triangle_wind_force[axis].data();
    double* __restrict out = ws.wind_force[axis].data();
    for (int p = r.begin; p < r.end; ++p) {
      double sum = 0.0;
      for (int k = start[p]; k < start[p + 1]; ++k) sum += tri[around[k]];
      out[p] = sum;
    }
  }
}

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

// Damped Verlet over [begin, end), written into last_position (swapped after):
// x(t+dt) = x(t) + (1 - d/100) (x(t) - x(t-dt)) + F/m dt^2; pinned masses stay.
void verlet(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws, Range r) {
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

// Spring forces and Verlet over the thread's masses r in blocks: a block's
// masses gather the forces of slots up to `lead` past them, so each block
// first computes the slots it lacks, and the forces it sums are still in
// cache. Slots [r.begin, computed_end) are done already, and those past r.end
// belong to the next thread (done before the barrier this follows). Returns
// the seconds spent on forces when `timed`.
double forces_then_verlet(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws,
                          Range r, int computed_end, int lead, bool timed) {
  constexpr int block = 256;  // masses: their forces, 6 families x 3 axes, fit in L1
  double force_seconds = 0.0;
  for (int start = r.begin; start < r.end; start += block) {
    const int stop = std::min(start + block, r.end);
    const int needed_end = std::min(stop + lead, r.end);
    if (needed_end > computed_end) {
      Clock::time_point mark = timed ? Clock::now() : Clock::time_point{};
      spring_forces(model, params, state, ws, {computed_end, needed_end});
      if (timed) force_seconds += seconds_since(mark);
      computed_end = needed_end;
    }
    verlet(model, params, state, ws, {start, stop});
  }
  return force_seconds;
}

// Whether forces_and_verlet_fused() may run: all six families on, and the
// first and last `lead` masses (whose springs leave the cloth) each inside one
// thread's range, far enough apart that no two threads compute a slot.
bool fusable(const ClothModel& model, const SimParams& params, int lead, int team) {
  for (const SpringFamily& fam : model.spring_families)
    if (!params.spring_type_enabled(static_cast<int>(fam.type))) return false;
  const int n = model.particle_count;
  return n >= 3 * lead && share(n, 0, team).end >= lead && share(n, team - 1, team).begin <= n - lead;
}

// Spring forces and Verlet over the thread's masses r: the masses within
// `lead` of either end of the cloth through the stored forces (their springs
// leave the cloth), the rest with forces_verlet_carried() in whole vectors
// (fused_forces.h) and forces_verlet_twice() for the few it leaves. Needs no
// other thread's work, so no barrier.
void forces_and_verlet_fused(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws,
                             Range r, int lead) {
  const int n = model.particle_count;
  const Range head = {r.begin, std::min(r.end, lead)}, tail = {std::max(r.begin, n - lead), r.end};
  for (const Range& edge : {head, tail}) {
    if (edge.begin >= edge.end) continue;
    spring_forces(model, params, state, ws, {edge.begin, std::min(edge.end + lead, n)});
    verlet(model, params, state, ws, edge);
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
void collide_static_range(const ClothModel& model, const Shape& shape, MayTouch may_touch, ClothState& state,
                          Range r) {
  constexpr int chunk = 64;
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  const double *lx = state.last_position[0].data(), *ly = state.last_position[1].data(),
               *lz = state.last_position[2].data();
  for (int start = r.begin; start < r.end; start += chunk) {
    const int len = std::min(chunk, r.end - start);
    std::uint8_t touch[chunk];
    for (int q = 0; q < len; ++q) {
      const int i = start + q;
      touch[q] = may_touch(x[i], y[i], z[i], lx[i], ly[i], lz[i]) & !model.pinned[i];
    }
    for (int q = 0; q < len; ++q)
      if (touch[q]) state.set(start + q, collide_shape(shape, state.get(start + q), state.get_last(start + q)));
  }
}

// Each collider sweeps the range in turn (masses are independent, so this is
// collide_all per mass with the loops swapped): the shape is made ready for
// the step [t0, t1] once per sweep (its pose, when it moves), and a sweep is
// one shape's loop.
void collide_range(const ClothModel& model, const Colliders& colliders, ClothState& state, double t0,
                   double t1, Range r) {
  for_each_collider(colliders, [&](const auto& shape) {
    using Shape = std::decay_t<decltype(shape)>;
    if constexpr (std::is_same_v<Shape, Plane>) {
      if (!shape.motion.moves()) return collide_static_range(model, shape, MayTouchPlane{shape}, state, r);
    } else if constexpr (std::is_same_v<Shape, Sphere>) {
      if (!shape.motion.moves()) return collide_static_range(model, shape, MayTouchSphere{shape}, state, r);
    }
    const ShapeInStep ready(shape, t0, t1);
    for (int i = r.begin; i < r.end; ++i) {
      if (model.pinned[i]) continue;
      state.set(i, ready.collide(state.get(i), state.get_last(i)));
    }
  });
}

}  // namespace
CLOTHSIM_SIMD_END

// The workspace is no kernel: built once, by the baseline target's copy of this file.
#if defined(CLOTHSIM_SIMD_BASELINE)
namespace clothsim {
using namespace CLOTHSIM_SIMD_NS;

StepWorkspace::StepWorkspace(const ClothModel& model) : robust(model) {
  // Padded by the largest offset so the Verlet gather can read slot
  // p + offset without a bounds test: the padding stays zero.
  const std::size_t padded = model.particle_count + max_family_offset(model);
  for (Coords& force : family_force)
    for (auto& axis : force) axis.assign(padded, 0.0);
  for (auto& axis : push_sum) axis.assign(model.particle_count, 0.0);
  push_count.assign(model.particle_count, 0);
  bucket_touched_last_step.assign(model.particle_count, 0);
  max_threads_ = std::max({omp_get_max_threads(), omp_get_num_procs(), 2});
  // a part per thread, up to parts_limit
  hash.reserve(model.particle_count, std::min(max_threads_, SpatialHash::parts_limit));
  // wind: per-triangle thirds, per-mass sums, and the triangles around each mass
  const int tris = static_cast<int>(model.triangles.size());
  for (auto& axis : triangle_wind_force) axis.assign(tris, 0.0);
  for (auto& axis : wind_force) axis.assign(model.particle_count, 0.0);
  vertex_triangle_start.assign(model.particle_count + 1, 0);
  for (const auto& tri : model.triangles)
    for (int v : tri) ++vertex_triangle_start[v + 1];
  for (int i = 0; i < model.particle_count; ++i) vertex_triangle_start[i + 1] += vertex_triangle_start[i];
  vertex_triangles.assign(vertex_triangle_start.back(), 0);
  std::vector<int> fill(vertex_triangle_start.begin(), vertex_triangle_start.end() - 1);
  for (int t = 0; t < tris; ++t)
    for (int v : model.triangles[t]) vertex_triangles[fill[v]++] = t;
}

}  // namespace clothsim
#endif

CLOTHSIM_SIMD_BEGIN

void accumulate_spring_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                              StepWorkspace& ws) {
  spring_forces(model, params, state, ws, {0, model.particle_count});
}

void accumulate_wind_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                            StepWorkspace& ws) {
  if (!params.wind.enabled()) return;
  wind_triangle_forces(model, params, state, ws, {0, static_cast<int>(model.triangles.size())});
  gather_wind_forces(ws, {0, model.particle_count});
}

void integrate_verlet(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws) {
  verlet(model, params, state, ws, {0, model.particle_count});
  swap_positions(state);
}

void self_collide(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws) {
  if (params.self_collision == SelfCollisionMode::off) return;
  ws.hash.build(state.position, model.hash_box_size());
  self_collide_buckets(model, params, state, ws, ws.hash.crowded_of(0));
  if (params.self_collision == SelfCollisionMode::robust) robust_self_collide(model, params, state, ws.robust);
}

void collide_objects(const ClothModel& model, const Colliders& colliders, ClothState& state,
                     const StepWorkspace&, double dt) {
  collide_range(model, colliders, state, state.time, state.time + dt, {0, model.particle_count});
}

Instability check_stability(const ClothModel& model, const ClothState& state) {
  const double limit = std::max(model.width, model.height);
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return std::string(buf);
  };
  for (int i = 0; i < model.particle_count; ++i) {
    const Vec3 p = state.get(i), last = state.get_last(i);
    Instability bad{true, state.step_count, i, ""};
    if (!p.allFinite()) {
      bad.reason = "mass " + std::to_string(i) + " has a non-finite position";
      return bad;
    }
    // hypot: no overflow to inf when the distance itself is finite
    const double moved = std::hypot(p.x() - last.x(), p.y() - last.y(), p.z() - last.z());
    if (!(moved <= limit)) {
      bad.reason = "mass " + std::to_string(i) + " moved " + text(moved) + " m in one step, more than the cloth's size (" +
                   text(limit) + " m)";
      return bad;
    }
  }
  return {};
}

void simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                    ClothState& state, StepWorkspace& ws, int steps) {
  const int n = model.particle_count;
  const bool self_collision = params.self_collision != SelfCollisionMode::off;
  const bool wind = params.wind.enabled();
  const int triangle_count = static_cast<int>(model.triangles.size());
  const Vec3 box = model.hash_box_size();
  const int lead = static_cast<int>(enabled_max_offset(model, params));
  StepProfile& prof = ws.profile;
  const int wanted = ws.threads > 0 ? ws.threads : n >= auto_parallel_threshold ? omp_get_max_threads() : 1;
  const int threads = n >= parallel_threshold ? std::min(wanted, ws.max_threads()) : 1;
  SpinBarrier barrier;
  // Stage times are booked by whichever thread arrives last at a barrier,
  // while the others wait: the time since the previous booking.
  Clock::time_point mark = Clock::now();
  double interleaved_force_time = 0.0;  // thread 0's, booked as forces rather than integrate
  std::atomic<int> provot_corrected{0};  // this step's, summed over the threads sharing Provot
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    barrier.reset(omp_get_num_threads());
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const Range mine = share(n, t, team);
    const Range my_triangles = share(triangle_count, t, team);
    const bool fused = fusable(model, params, lead, team);
    // Waits for every thread, then books the time since the last booking (plus `then`'s own time) to `slot`.
    auto sync = [&](double& slot, auto&& then) {
      barrier.wait([&] {
        then();
        slot += seconds_since(mark);
      });
    };
    auto nothing = [] {};
    for (int s = 0; s < steps; ++s) {
      // forces: wind (skipped entirely when off), external and springs
      if (wind) {
        wind_triangle_forces(model, params, state, ws, my_triangles);
        barrier.wait();
        gather_wind_forces(ws, mine);
      }
      // spring forces and damped Verlet (new position into last_position)
      if (fused) {  // one pass, booked as forces (integrate stays 0)
        forces_and_verlet_fused(model, params, state, ws, mine, lead);
        sync(prof.forces, [&] { swap_positions(state); });
      } else {  // interleaved; first the slots that the thread before this one gathers
        const int lead_end = std::min(mine.begin + lead, mine.end);
        spring_forces(model, params, state, ws, {mine.begin, lead_end});
        sync(prof.forces, nothing);
        const double force_time = forces_then_verlet(model, params, state, ws, mine, lead_end, lead, t == 0);
        if (t == 0) interleaved_force_time = force_time;
        sync(prof.integrate, [&] {
          swap_positions(state);
          prof.forces += interleaved_force_time;
          prof.integrate -= interleaved_force_time;
        });
      }
      // keep masses of the cloth apart
      if (self_collision) {
        // the counting sort by parts, a part per thread (up to the hash's
        // parts): each lists its own masses and takes the buckets whose
        // first mass is its own; then the buckets shared out by their pairs
        const int parts = std::min(team, ws.hash.max_parts());
        const bool sorts = t < parts;
        // (one thread: nobody to meet)
        auto meet = [&] {
          if (team > 1) barrier.wait();
        };
        if (sorts) ws.hash.count(state.position, box, t, parts);
        meet();
        if (sorts) ws.hash.measure(state.position, t, parts);
        meet();
        if (sorts) ws.hash.place(t, parts);
        meet();
        if (sorts) ws.hash.scatter(state.position, t, parts);
        meet();
        const SpatialHash::Runs runs = ws.hash.crowded_share(t, team);
        for (int k = 0; k < runs.count; ++k) self_collide_buckets(model, params, state, ws, runs.run[k]);
        sync(prof.self_collision, [&] {
          // one thread: its contacts chain (Gauss-Seidel)
          if (params.self_collision == SelfCollisionMode::robust) robust_self_collide(model, params, state, ws.robust);
        });
      }
      // push masses out of the colliders, at their poses over this step (state.time is its start)
      collide_range(model, colliders, state, state.time, state.time + params.dt(), mine);
      // then, on the last thread to get here: springs past the tear limit
      // break (docs/tearing.md); then no spring longer than 1.1 rest length,
      // family by family, with the sequential pass's bits either way: a
      // family is swept by one thread, or by all, each its share of the
      // family's chains (provot_family_part). Where the last step corrected
      // more than 1 in 20 springs (the 400x400 seed scene corrects 42%, the
      // others 0.2-1.2%) all families are shared; otherwise only those along
      // rows, whose chains lie in each thread's own masses (sharing columns
      // and diagonals there moved more data between the cores than it saved).
      const bool stormy = static_cast<std::size_t>(ws.provot_corrections) * 20 > model.spring_count();
      const bool splits = stormy && provot_splits(model);
      auto shared = [&](int f) {
        return team > 1 && (splits || (model.spring_families[f].dy == 0 && n >= shared_rows_threshold));
      };
      auto end_step = [&](int corrected) {
        ws.provot_corrections = corrected;
        state.time += params.dt();
        ++state.step_count;
        ++prof.steps;
        prof.provot += seconds_since(mark);
      };
      // families [f, g) (up to the next shared one) by the last thread to reach the barrier
      int f = 0, g = 0;
      auto next_shared = [&] {
        while (g < spring_family_count && !shared(g)) ++g;
      };
      auto sweep_serial_families = [&] {
        provot_corrected.fetch_add(provot_sweep_families(model, state, f, g), std::memory_order_relaxed);
        if (g == spring_family_count) end_step(provot_corrected.exchange(0, std::memory_order_relaxed));
      };
      next_shared();
      barrier.wait([&] {
        prof.colliders += seconds_since(mark);
        if (params.tearing()) tear_springs(model, params, state);
        sweep_serial_families();
      });
      // family g is shared: every thread sweeps its part, then the serial ones after it
      while (g < spring_family_count) {
        provot_corrected.fetch_add(provot_family_part(model, state, g, t, team), std::memory_order_relaxed);
        f = ++g;
        next_shared();
        barrier.wait(sweep_serial_families);
      }
    }
  }
}

void step(const ClothModel& model, const Colliders& colliders, const SimParams& params, ClothState& state,
          StepWorkspace& ws) {
  CLOTHSIM_SIMD_NS::simulate_steps(model, colliders, params, state, ws, 1);
}

CLOTHSIM_SIMD_END
