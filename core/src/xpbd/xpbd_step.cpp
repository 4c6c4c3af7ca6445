// The xpbd solver's substep as a list of stages (xpbd_simulate_steps(), at
// the end), on the scheduler both solvers share (stage_team.h). The springs
// are shared by rows, colour by colour; the self-contacts run on one thread
// (Gauss-Seidel in list order), so the bits do not depend on the thread count.
#include "xpbd_step.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "../step_formulas.h"
#include "../verlet_kernels.h"
#include "clothsim/stage_team.h"
#include "clothsim/tearing.h"
#include "distance_constraints.h"
#include "self_contacts.h"

CLOTHSIM_SIMD_BEGIN
namespace {

// The self-contacts are no kernel (simd_target.h): their functions are
// those of namespace clothsim itself, not of this target's.
namespace contacts = ::clothsim::xpbd;

// What every stage reads: the step's inputs and the solver's scratch.
struct XpbdContext {
  const ClothModel& model;
  const Colliders& colliders;
  const SimParams& params;
  ClothState& state;
  StepWorkspace& ws;
  XpbdContactRule rule;
  xpbd::ConstraintGains gains;
  xpbd::ConstraintGains limit_only;  // gain 0: only the 10% limit
  bool self_collision;
  bool& rebuild;  // the self-contact stage's decisions, shared by the team
  bool& search;
  double& slack;
  std::atomic<int>& next_chunk;  // the search's next chunk of masses
  std::array<std::atomic<int>, 5>& limit_rows;  // rows far past the limit in each of a substep's last sweeps
};

// The neighbour list at the state's positions, made from the candidates
// of the last search while they hold, else from a new one by the whole team
// (self_contacts.h's steps): the list a search at this state finds,
// whatever the thread count. Candidates that stop holding are mended where
// few masses moved, else searched for again, reaching a slack farther
// where mends may follow (search_slack).
void make_neighbour_list(const XpbdContext& c, StageTeam& team, bool frame_start) {
  XpbdWorkspace& xws = c.ws.xpbd;
  const int n = c.model.particle_count;
  if (xws.searched) {  // how far the masses moved since the search, each thread over its own
    const Range mine = team.share(n);
    xws.thread_displacements[team.thread()] =
        contacts::displacements_since(c.state, xws.candidates_at, mine.begin, mine.end);
  }
  team.serial([&] {
    c.search = !contacts::candidates_still_valid(c.model, c.rule, xws, team.size()) &&
               !contacts::mend_candidates(c.model, c.state, c.rule, xws);
    c.slack = c.search ? contacts::search_slack(c.state, xws, c.rule, frame_start) : 0.0;
    if (xws.thread_selected.size() < static_cast<std::size_t>(team.size()))
      xws.thread_selected.resize(team.size());
    c.next_chunk = 0;
  });
  if (c.search) {
    team.serial([&] { contacts::place_cells(c.model, c.state, c.rule, c.slack, xws, team.size()); });
    const Range mine = team.share(n);
    contacts::find_cells(c.state, xws, mine.begin, mine.end);
    team.serial([&] { contacts::sort_by_cell(c.model, c.state, xws); });
    // entries (masses in cell order) in chunks to whichever thread is free:
    // a folded part has many more near masses than a flat one, and the
    // pairs come out in (i, j) order whoever found them
    constexpr int chunk = 256;
    for (int begin; (begin = chunk * c.next_chunk.fetch_add(1, std::memory_order_relaxed)) < n;)
      contacts::find_pairs(c.rule, xws, team.thread(), begin, std::min(n, begin + chunk));
    team.serial([&] { contacts::gather_pairs(xws, team.size()); });
    const Range ordered = contacts::selection_share(xws, team.thread(), team.size());
    contacts::order_pairs(xws, ordered.begin, ordered.end);
    team.serial([&] { contacts::finish_search(xws); });
  }
  contacts::select_share(c.model, c.state, c.rule, xws, team.thread(),
                         contacts::selection_share(xws, team.thread(), team.size()));
  team.serial([&] { contacts::join_selections(c.state, xws, team.size()); });
}

// Damped Verlet under gravity and wind alone over masses r, into
// last_position (swapped after): where the constraints start from. A mass
// near another layer (in the neighbour list) moves at most rule.max_move,
// so no contact is stepped over.
void predict(const XpbdContext& c, Range r) {
  const ClothModel& model = c.model;
  const SimParams& params = c.params;
  ClothState& state = c.state;
  const double mass = model.point_mass(params), dt = params.dt();
  const double keep = params.velocity_kept_per_step(), dt2_over_m = dt * dt / mass;
  const bool wind = params.wind.enabled();
  const double* w = model.free_weight.data();
  for (int axis = 0; axis < 3; ++axis) {
    const double external = mass * params.gravity[axis];  // N
    const double* __restrict cur = state.position[axis].data();
    double* __restrict next = state.last_position[axis].data();
    const double* __restrict wind_force = c.ws.wind_force[axis].data();
    for (int i = r.begin; i < r.end; ++i) {
      const double force = wind ? external + wind_force[i] : external;
      next[i] = verlet_position(cur[i], next[i], w[i], keep, force, dt2_over_m);
    }
  }
  if (!c.self_collision || !c.ws.xpbd.built) return;
  const std::uint8_t* near = c.ws.xpbd.has_neighbours.data();
  for (int i = r.begin; i < r.end; ++i) {
    if (!near[i]) continue;
    const Vec3 now = state.get(i), next = state.get_last(i);
    const double moved = (next - now).norm();
    if (moved <= c.rule.max_move) continue;
    const Vec3 capped = now + (c.rule.max_move / moved) * (next - now);
    for (int axis = 0; axis < 3; ++axis) state.last_position[axis][i] = capped[axis];
  }
}

// Every family, colour by colour: the threads take the blocks of rows,
// then the bands between them (distance_constraints.h); where `far_past`
// is given, the team's rows with a spring more than 1% past the limit are
// added to it (read after the last barrier, the same on every thread).
void sweep_springs(const XpbdContext& c, StageTeam& team, const xpbd::ConstraintGains& gains,
                   std::atomic<int>* far_past = nullptr, xpbd::RowTouches* touches = nullptr) {
  const int blocks = xpbd::sweep_block_count(c.model);
  // a contiguous share of [0, count) for this thread
  const auto mine = [&](int count, auto&& sweep) {
    const int first = count * team.thread() / team.size(), last = count * (team.thread() + 1) / team.size();
    for (int k = first; k < last; ++k) sweep(k);
  };
  int rows_far_past = 0;
  mine(blocks, [&](int k) {
    rows_far_past += xpbd::sweep_rows(c.model, gains, c.state, xpbd::sweep_block(c.model, k), touches);
  });
  team.wait();
  mine(blocks - 1, [&](int k) {
    rows_far_past += xpbd::sweep_rows(c.model, gains, c.state, xpbd::sweep_band(c.model, k), touches);
  });
  if (far_past) far_past->fetch_add(rows_far_past, std::memory_order_relaxed);
  team.wait();
}

bool frame_start(const XpbdContext& c) {
  return c.state.step_count % static_cast<std::uint64_t>(c.params.simulation_steps) == 0;
}

// gravity, wind and inertia: where each mass would go unconstrained; a
// frame starts with the list a search at its first state finds, so a frame
// restored from the viewer's history (which keeps no list) starts with the
// list it had
void predict_stage(const XpbdContext& c, StageTeam& team) {
  if (c.self_collision && frame_start(c)) {
    make_neighbour_list(c, team, true);
    team.end_stage(c.ws.profile.self_collision);
  }
  if (c.params.wind.enabled()) team.serial([&] { accumulate_wind_forces(c.model, c.params, c.state, c.ws); });
  predict(c, team.share(c.model.particle_count));
  team.end_stage(c.ws.profile.forces, [&] {
    for (int axis = 0; axis < 3; ++axis) std::swap(c.state.position[axis], c.state.last_position[axis]);
  });
}

// the springs as compliant constraints with the 10% limit, then the tethers to the pins
void springs_stage(const XpbdContext& c, StageTeam& team) {
  sweep_springs(c, team, c.gains);
  if (c.ws.xpbd.tether_count > 0) {
    const Range mine = team.share(c.model.particle_count);
    xpbd::pull_tethers(c.state, c.ws.xpbd, mine.begin, mine.end);
  }
  team.end_stage(c.ws.profile.provot);
}

// the cloth off itself, with the frame's list, built again sooner when the
// masses have moved too far apart for it to hold every contact
void self_contact_stage(const XpbdContext& c, StageTeam& team) {
  if (!c.self_collision) return;
  XpbdWorkspace& xws = c.ws.xpbd;
  // how far the masses moved, each thread over its own (the ones it moved:
  // none of them crosses to the other core for the test)
  if (xws.built) {
    const Range mine = team.share(c.model.particle_count);
    xws.thread_displacements[team.thread()] =
        contacts::displacements_since(c.state, xws.built_at, mine.begin, mine.end);
  }
  team.serial([&] {
    c.rebuild = !contacts::neighbours_still_valid(xws, c.rule, team.size()) &&
                !contacts::update_neighbours(c.model, c.state, c.rule, xws);
  });
  if (c.rebuild) make_neighbour_list(c, team, false);
  team.end_stage(c.ws.profile.self_collision,
                 [&] { contacts::project_contacts(c.model, c.state, c.ws.xpbd, c.params.self_friction); });
}

// out of the colliders, at their poses over the substep, their friction
// converted to the substep (the same share per second as the verlet
// solver's), each thread its share of the masses (a mass's push reads no other mass)
void colliders_stage(const XpbdContext& c, StageTeam& team) {
  verlet_solver::collide_range(c.model, c.colliders, c.state, c.state.time, c.state.time + c.params.dt(),
                               team.share(c.model.particle_count), &c.params);
  team.end_stage(c.ws.profile.colliders);
}

// the 10% limit once more (what the pushes out stretched), and again
// while the last sweep found a spring more than 1% past it, up to
// limit_rows.size() sweeps (a sweep's moves along one spring stretch the
// next: a fold's contacts leave such springs, a drape none); then tearing
// and the clock
void limit_and_tear_stage(const XpbdContext& c, StageTeam& team) {
  // each sweep numbered, so the later ones check only the rows moved since
  // (every thread reads the same count: it changes after the last barrier)
  xpbd::RowTouches touches{c.ws.xpbd.row_touched_at.data(), c.ws.xpbd.limit_sweeps + 1, true};
  sweep_springs(c, team, c.limit_only, &c.limit_rows[0], &touches);
  touches.first = false;
  for (std::size_t k = 1; k < c.limit_rows.size(); ++k) {
    if (c.limit_rows[k - 1].load(std::memory_order_relaxed) == 0) break;
    ++touches.sweep;
    sweep_springs(c, team, c.limit_only, &c.limit_rows[k], &touches);
  }
  team.end_stage(c.ws.profile.provot, [&] {
    c.ws.xpbd.limit_sweeps = touches.sweep;
    // every thread has read the counts: zero for the next substep
    for (std::atomic<int>& rows : c.limit_rows) rows = 0;
    if (c.params.tearing()) tear_springs(c.model, c.params, c.state);
    c.state.time += c.params.dt();
    ++c.state.step_count;
    ++c.ws.profile.steps;
  });
}

void size_workspace(const ClothModel& model, XpbdWorkspace& ws, int threads) {
  if (ws.thread_displacements.size() < static_cast<std::size_t>(threads))
    ws.thread_displacements.resize(threads);
  if (ws.has_neighbours.size() != static_cast<std::size_t>(model.particle_count))
    ws.built = ws.searched = false;
  if (ws.tethered_pins != model.pinned) xpbd::make_tethers(model, ws);
  ws.row_touched_at.resize(model.num_height_points, 0);
}

}  // namespace

void xpbd_simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                         ClothState& state, StepWorkspace& ws, int steps, const StepOptions& options) {
  const int threads = step_team_size(model, options);
  size_workspace(model, ws.xpbd, threads);
  bool rebuild = false, search = false;
  double slack = 0.0;
  std::atomic<int> next_chunk{0};
  std::array<std::atomic<int>, 5> limit_rows{};
  const XpbdContext c{model,
                      colliders,
                      params,
                      state,
                      ws,
                      xpbd_contact_rule(model),
                      xpbd::constraint_gains(model, params),
                      {},
                      params.self_collision != SelfCollisionMode::off,
                      rebuild,
                      search,
                      slack,
                      next_chunk,
                      limit_rows};
  StageTeam::run(threads, [&](StageTeam& team) {
    for (int s = 0; s < steps; ++s) {
      predict_stage(c, team);
      springs_stage(c, team);
      self_contact_stage(c, team);
      colliders_stage(c, team);
      limit_and_tear_stage(c, team);
    }
  });
}

CLOTHSIM_SIMD_END
