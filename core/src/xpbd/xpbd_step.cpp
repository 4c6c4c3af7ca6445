// The xpbd solver's substep, stage by stage (docs/solvers.md). The stages
// run in one OpenMP parallel region per call, each thread over its share of
// the masses or rows, a barrier wherever a stage reads what another thread
// wrote; the self-contacts run on the last thread to arrive (Gauss-Seidel in
// list order), so the bits do not depend on the thread count.
#include "xpbd_step.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "../step_formulas.h"
#include "clothsim/spin_barrier.h"
#include "clothsim/tearing.h"
#include "distance_constraints.h"
#include "self_contacts.h"

namespace clothsim {
namespace {

using Clock = std::chrono::steady_clock;

// Grids smaller than this run on one thread: the barriers cost more than they save.
constexpr int parallel_threshold = 1024;
// With the thread count left to the stepper, grids smaller than this run on one thread.
constexpr int auto_parallel_threshold = 20000;

double seconds_since(Clock::time_point& mark) {
  const auto now = Clock::now();
  const double s = std::chrono::duration<double>(now - mark).count();
  mark = now;
  return s;
}

struct Share {
  int begin, end;
};

// Thread t's share of [0, n), cut at multiples of 8 (one cache line of doubles).
Share share(int n, int t, int threads) {
  auto cut = [&](int k) { return k == threads ? n : std::min(n, (int)((long long)n * k / threads) & ~7); };
  return {cut(t), cut(t + 1)};
}

// Damped Verlet under gravity and wind alone over masses [begin, end), into
// last_position (swapped after): where the constraints start from. A mass
// near another layer (in the neighbour list) moves at most rule.max_move,
// so no contact is stepped over.
void predict(const ClothModel& model, const SimParams& params, ClothState& state, const StepWorkspace& ws,
             const XpbdContactRule& rule, bool capped, Share r) {
  const double mass = model.point_mass(params), dt = params.dt();
  const double keep = params.velocity_kept_per_step(), dt2_over_m = dt * dt / mass;
  const bool wind = params.wind.enabled();
  const double* w = model.free_weight.data();
  for (int axis = 0; axis < 3; ++axis) {
    const double external = mass * params.gravity[axis];  // N
    const double* __restrict cur = state.position[axis].data();
    double* __restrict next = state.last_position[axis].data();
    const double* __restrict wind_force = ws.wind_force[axis].data();
    for (int i = r.begin; i < r.end; ++i) {
      const double force = wind ? external + wind_force[i] : external;
      next[i] = verlet_position(cur[i], next[i], w[i], keep, force, dt2_over_m);
    }
  }
  if (!capped) return;
  const std::uint8_t* near = ws.xpbd.has_neighbours.data();
  for (int i = r.begin; i < r.end; ++i) {
    if (!near[i]) continue;
    const Vec3 now = state.get(i), next = state.get_last(i);
    const double moved = (next - now).norm();
    if (moved <= rule.max_move) continue;
    const Vec3 capped_next = now + (rule.max_move / moved) * (next - now);
    for (int axis = 0; axis < 3; ++axis) state.last_position[axis][i] = capped_next[axis];
  }
}

void size_workspace(const ClothModel& model, int threads, XpbdWorkspace& ws) {
  const std::size_t scratch = static_cast<std::size_t>(xpbd::row_scratch_size(model)) * threads;
  if (ws.row_scratch.size() < scratch) ws.row_scratch.assign(scratch, 0.0);
  if (ws.has_neighbours.size() != static_cast<std::size_t>(model.particle_count)) ws.built = false;
  if (ws.tethered_pins != model.pinned) xpbd::make_tethers(model, ws);
}

}  // namespace

XpbdContactRule xpbd_contact_rule(const ClothModel& model) {
  const double spacing_x = model.width / std::max(1, model.num_width_points - 1);
  const double spacing_y = model.height / std::max(1, model.num_height_points - 1);
  XpbdContactRule rule;
  rule.distance = std::max(2.0 * model.thickness, 0.9 * std::min(spacing_x, spacing_y));
  rule.margin = rule.distance;
  rule.max_move = 0.5 * rule.distance;
  return rule;
}

void xpbd_simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                         ClothState& state, StepWorkspace& ws, int steps) {
  const int n = model.particle_count;
  const int wanted = ws.threads > 0 ? ws.threads : n >= auto_parallel_threshold ? omp_get_max_threads() : 1;
  const int threads = n >= parallel_threshold ? std::min(wanted, ws.max_threads()) : 1;
  XpbdWorkspace& xws = ws.xpbd;
  size_workspace(model, threads, xws);
  const bool self_collision = params.self_collision != SelfCollisionMode::off;
  const XpbdContactRule rule = xpbd_contact_rule(model);
  const xpbd::ConstraintGains gains = xpbd::constraint_gains(model, params);
  const xpbd::ConstraintGains limit_only{};  // gain 0: no compliant step
  StepProfile& prof = ws.profile;
  SpinBarrier barrier;
  Clock::time_point mark = Clock::now();
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    barrier.reset(omp_get_num_threads());
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const Share mine = share(n, t, team);
    double* scratch = xws.row_scratch.data() + static_cast<std::size_t>(xpbd::row_scratch_size(model)) * t;
    // waits for every thread; the last to arrive runs `then` and books the time since the last booking to `slot`
    auto sync = [&](double& slot, auto&& then) {
      barrier.wait([&] {
        then();
        slot += seconds_since(mark);
      });
    };
    auto nothing = [] {};
    // every family, colour by colour, each thread its share of the rows
    auto sweep_springs = [&](const xpbd::ConstraintGains& g) {
      for (int f = 0; f < spring_family_count; ++f) {
        const xpbd::RowSpan rows = xpbd::family_rows(model, f);
        const Share my_rows = share(rows.end - rows.begin, t, team);
        for (int colour = 0; colour < 2; ++colour) {
          xpbd::sweep_family_colour(model, g, state, f, colour, rows.begin + my_rows.begin, rows.begin + my_rows.end,
                                    scratch);
          if (team > 1) barrier.wait();
        }
      }
    };
    for (int s = 0; s < steps; ++s) {
      // gravity, wind and inertia: where each mass would go unconstrained
      if (params.wind.enabled()) barrier.wait([&] { accumulate_wind_forces(model, params, state, ws); });
      predict(model, params, state, ws, rule, self_collision && xws.built, mine);
      sync(prof.forces, [&] {
        for (int axis = 0; axis < 3; ++axis) std::swap(state.position[axis], state.last_position[axis]);
      });
      // the springs, one colour of one family at a time, the rows shared out
      sweep_springs(gains);
      // pinned cloth: every mass within reach of its pins
      if (!xws.tether_pin.empty()) {
        xpbd::pull_tethers(model, state, xws, mine.begin, mine.end);
        if (team > 1) barrier.wait();
      }
      sync(prof.provot, nothing);
      // the cloth off itself: the list rebuilt each frame, or sooner when the
      // masses have moved too far apart for it to hold every contact
      if (self_collision)
        sync(prof.self_collision, [&] {
          const bool frame_start = state.step_count % static_cast<std::uint64_t>(params.simulation_steps) == 0;
          if (frame_start || !xpbd::neighbours_still_valid(state, xws, rule))
            xpbd::build_neighbours(model, state, rule, xws);
          xpbd::project_contacts(model, state, xws, params.self_friction);
        });
      // out of the colliders, at their poses over the substep; then the 10%
      // limit once more (what the pushes out stretched), and tearing
      sync(prof.colliders, [&] { collide_objects(model, colliders, state, ws, params.dt()); });
      sweep_springs(limit_only);
      sync(prof.provot, [&] {
        if (params.tearing()) tear_springs(model, params, state);
        state.time += params.dt();
        ++state.step_count;
        ++prof.steps;
      });
    }
  }
}

}  // namespace clothsim
