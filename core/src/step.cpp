// The verlet solver's step: its stages in the order they run
// (simulate_steps(), at the end), each with how its work is shared between
// the threads of a StageTeam (stage_team.h). The kernels they call are in
// verlet_kernels.cpp, provot.cpp and point_self_collision.cpp.
#include "clothsim/step.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>

#include "clothsim/stage_team.h"
#include "clothsim/tearing.h"
#include "point_self_collision.h"
#include "provot.h"
#include "simd_target.h"
#include "verlet_kernels.h"
#include "xpbd/xpbd_step.h"

// The functions that are no kernel: once, in the baseline target's copy of
// this file (simd_target.h), in namespace clothsim itself.
#if defined(CLOTHSIM_SIMD_BASELINE)
namespace clothsim {
namespace {

// Grids smaller than this run on one thread: the barriers cost more than they save.
constexpr int parallel_threshold = 1024;
// With the thread count left to the stepper (StepOptions::threads = 0), grids
// smaller than this run on one thread: each step's positions move between the
// cores' caches, which costs more than a second thread saves on small grids
// (measured in docs/performance.md).
constexpr int auto_parallel_threshold = 20000;

}  // namespace

int step_team_size(const ClothModel& model, const StepOptions& options) {
  const int n = model.particle_count;
  if (n < parallel_threshold) return 1;
  if (options.threads > 0) return options.threads;
  return n >= auto_parallel_threshold ? default_thread_count() : 1;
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

}  // namespace clothsim
#endif

CLOTHSIM_SIMD_BEGIN

using namespace verlet_solver;

namespace {

// Grids smaller than this sweep Provot's families along rows on one thread
// too, when calm: the barriers between families cost more than the second
// thread saves.
constexpr int shared_rows_threshold = 10000;

const Colliders no_colliders;  // for the one-stage entry points, which collide nothing

// What the team's threads share within one call, besides the step's context.
struct TeamShared {
  std::atomic<int> provot_corrected{0};  // this step's, summed over the threads sharing Provot
  double forces_in_integrate = 0.0;      // thread 0's force time inside the interleaved Verlet
};

// One thread's part of every stage, fixed for the call.
struct ThreadPlan {
  Range masses, triangles;
  int lead;    // how far past a mass the slots reach whose springs end on it
  bool fused;  // forces and Verlet in one pass
};

// Whether forces_and_verlet_fused() may run: all six families on, and the
// first and last `lead` masses (whose springs leave the cloth) each inside one
// thread's range, far enough apart that no two threads compute a slot.
bool fusable(const ClothModel& model, const SimParams& params, int lead, int team) {
  for (const SpringFamily& fam : model.spring_families)
    if (!params.spring_type_enabled(static_cast<int>(fam.type))) return false;
  const int n = model.particle_count;
  return n >= 3 * lead && share_of(n, 0, team).end >= lead && share_of(n, team - 1, team).begin <= n - lead;
}

// This thread's shares of the masses and triangles, and which forces path it takes.
ThreadPlan plan_for(const StepContext& c, const StageTeam& team) {
  const int lead = enabled_max_offset(c.model, c.params);
  return {team.share(c.model.particle_count), team.share(static_cast<int>(c.model.triangles.size())), lead,
          fusable(c.model, c.params, lead, team.size())};
}

// The wind (skipped entirely when still): each triangle's force, then each
// mass sums its triangles'. Booked with the forces.
void wind_stage(const StepContext& c, StageTeam& team, const ThreadPlan& plan) {
  if (!c.params.wind.enabled()) return;
  wind_triangle_forces(c, plan.triangles);
  team.wait();  // a mass's triangles are any thread's
  gather_wind_forces(c, plan.masses);
}

// Spring forces, gravity and damped Verlet (the new position into
// last_position, swapped once all are done). All six families on: one pass,
// booked as forces (integrate stays 0). Otherwise interleaved in blocks, after
// the slots that the thread before this one gathers.
void forces_and_verlet_stage(const StepContext& c, StageTeam& team, const ThreadPlan& plan,
                             TeamShared& shared) {
  StepProfile& prof = c.ws.profile;
  if (plan.fused) {
    forces_and_verlet_fused(c, plan.masses, plan.lead);
    team.end_stage(prof.forces, [&] { swap_positions(c.state); });
    return;
  }
  const Range mine = plan.masses;
  const int lead_end = std::min(mine.begin + plan.lead, mine.end);
  spring_forces(c, {mine.begin, lead_end});
  team.end_stage(prof.forces);
  const bool timed = team.thread() == 0;  // one thread's split between forces and Verlet stands for all
  const double force_time = forces_then_verlet(c, mine, lead_end, plan.lead, timed);
  if (timed) shared.forces_in_integrate = force_time;
  team.end_stage(prof.integrate, [&] {
    swap_positions(c.state);
    prof.forces += shared.forces_in_integrate;
    prof.integrate -= shared.forces_in_integrate;
  });
}

// Masses of the cloth kept apart. The hash's counting sort runs by parts, a
// part per thread (up to the hash's parts), each listing its own masses and
// taking the buckets whose first mass is its own; then the crowded buckets
// are shared out by their pairs. The robust mode's contacts chain
// (Gauss-Seidel), so it runs on one thread.
void self_collision_stage(const StepContext& c, StageTeam& team) {
  const SimParams& params = c.params;
  if (params.self_collision == SelfCollisionMode::off) return;
  SpatialHash& hash = c.ws.hash;
  const Coords& position = c.state.position;
  const int t = team.thread(), parts = std::min(team.size(), hash.max_parts());
  const bool sorts = t < parts;
  if (sorts) hash.count(position, c.model.hash_box_size(), t, parts);
  team.wait();
  if (sorts) hash.measure(position, t, parts);
  team.wait();
  if (sorts) hash.place(t, parts);
  team.wait();
  if (sorts) hash.scatter(position, t, parts);
  team.wait();
  const SpatialHash::Runs runs = hash.crowded_share(t, team.size());
  for (int k = 0; k < runs.count; ++k) self_collide_buckets(c.model, params, c.state, c.ws, runs.run[k]);
  team.end_stage(c.ws.profile.self_collision, [&] {
    if (params.self_collision == SelfCollisionMode::robust)
      robust_self_collide(c.model, params, c.state, c.ws.robust);
  });
}

// Masses pushed out of the colliders, at their poses over this step
// (state.time is its start). Masses are independent: no barrier of its own,
// the next stage's first one ends it.
void colliders_stage(const StepContext& c, const ThreadPlan& plan) {
  collide_range(c.model, c.colliders, c.state, c.state.time, c.state.time + c.params.dt(), plan.masses);
}

// Whether family f's Provot sweep is shared by the team, each thread its
// share of the family's chains (provot_family_part: the sequential pass's
// bits either way), rather than run by one thread between barriers. Where the
// last step corrected more than 1 in 20 springs (a stormy cloth) every family
// is shared; otherwise only those along rows on large cloths, whose chains
// lie in each thread's own masses (sharing columns and diagonals of a calm
// cloth moved more data between the cores than it saved).
bool provot_shared(const StepContext& c, int team, int f) {
  if (team == 1) return false;
  const bool stormy = static_cast<std::size_t>(c.ws.carried.provot_corrections) * 20 > c.model.spring_count();
  if (stormy && provot_splits(c.model)) return true;
  return c.model.spring_families[f].dy == 0 && c.model.particle_count >= shared_rows_threshold;
}

// Springs past the tear limit break (docs/tearing.md, one thread), then no
// spring longer than 1.1 rest length, family by family in order: a run of
// unshared families on the last thread to arrive, then a shared one on all,
// and so on. The last family ends the step.
void tear_and_provot_stage(const StepContext& c, StageTeam& team, TeamShared& shared) {
  StepProfile& prof = c.ws.profile;
  bool shares[spring_family_count];
  for (int f = 0; f < spring_family_count; ++f) shares[f] = provot_shared(c, team.size(), f);
  auto end_step = [&] {
    c.ws.carried.provot_corrections = shared.provot_corrected.exchange(0, std::memory_order_relaxed);
    c.state.time += c.params.dt();
    ++c.state.step_count;
    ++prof.steps;
    team.book(prof.provot);
  };
  // families [f, g) up to the next shared one, on the last thread to arrive
  int f = 0, g = 0;
  auto next_shared = [&] {
    while (g < spring_family_count && !shares[g]) ++g;
  };
  auto sweep_unshared = [&] {
    shared.provot_corrected.fetch_add(provot_sweep_families(c.model, c.state, f, g),
                                      std::memory_order_relaxed);
    if (g == spring_family_count) end_step();
  };
  next_shared();
  team.serial([&] {
    team.book(prof.colliders);  // the colliders stage ends here
    if (c.params.tearing()) tear_springs(c.model, c.params, c.state);
    sweep_unshared();
  });
  while (g < spring_family_count) {
    shared.provot_corrected.fetch_add(provot_family_part(c.model, c.state, g, team.thread(), team.size()),
                                      std::memory_order_relaxed);
    f = ++g;
    next_shared();
    team.serial(sweep_unshared);
  }
}

}  // namespace

void accumulate_spring_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                              StepWorkspace& ws) {
  // the force kernels only read the state
  spring_forces({model, no_colliders, params, const_cast<ClothState&>(state), ws}, {0, model.particle_count});
}

void accumulate_wind_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                            StepWorkspace& ws) {
  if (!params.wind.enabled()) return;
  const StepContext c{model, no_colliders, params, const_cast<ClothState&>(state), ws};
  wind_triangle_forces(c, {0, static_cast<int>(model.triangles.size())});
  gather_wind_forces(c, {0, model.particle_count});
}

void integrate_verlet(const ClothModel& model, const SimParams& params, ClothState& state, StepWorkspace& ws) {
  verlet({model, no_colliders, params, state, ws}, {0, model.particle_count});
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

void simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                    ClothState& state, StepWorkspace& ws, int steps, const StepOptions& options) {
  const StepContext c{model, colliders, params, state, ws};
  TeamShared shared;
  if (params.solver == Solver::xpbd) return xpbd_simulate_steps(model, colliders, params, state, ws, steps, options);
  ws.size_for_verlet(model);
  StageTeam::run(step_team_size(model, options), [&](StageTeam& team) {
    const ThreadPlan plan = plan_for(c, team);
    for (int s = 0; s < steps; ++s) {
      wind_stage(c, team, plan);
      forces_and_verlet_stage(c, team, plan, shared);
      self_collision_stage(c, team);
      colliders_stage(c, plan);
      tear_and_provot_stage(c, team, shared);
    }
  });
}

void step(const ClothModel& model, const Colliders& colliders, const SimParams& params, ClothState& state,
          StepWorkspace& ws, const StepOptions& options) {
  CLOTHSIM_SIMD_NS::simulate_steps(model, colliders, params, state, ws, 1, options);
}

CLOTHSIM_SIMD_END
