// The xpbd solver: its constraint and contact functions against hand
// computation, its colour sweeps against a plain loop, and the physics the
// issue asks of it (free fall, pins, drapes against the verlet solver, no
// crossing, every collider) on the shipped scenes.
#include "clothsim/xpbd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include "clothsim/cloth_metrics.h"
#include "clothsim/crossings.h"
#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "clothsim/stage_team.h"
#include "clothsim/step.h"
#include "expect_vec3.h"
#include "portable_pow.h"
#include "test_support.h"
#include "xpbd/distance_constraints.h"
#include "xpbd/self_contacts.h"

namespace clothsim {
namespace {

using Sim = test::Run;
// the sweeps of the baseline SIMD target, which the test is compiled for (tests/CMakeLists.txt)
namespace sweeps = CLOTHSIM_SIMD_NS::xpbd;
using test::shipped_scene;

Scene as_xpbd(Scene s) {
  use_solver(s, Solver::xpbd);
  return s;
}

TEST(XpbdDistance, MovesBothEndsByTheCompliantShareAlongTheirLine) {
  // rest 1, length 2, gain 1: n gain / (n gain + 1) = 2/3 of the stretch goes, so the
  // length becomes 2 - 2/3 = 4/3 < 1.1? no: min(4/3, 1.1) = 1.1, the limit holds it
  Vec3 a(2, 0, 0), b(0, 0, 0);
  xpbd_distance(a, b, 1, 1, 1.0, 1.0, true);
  EXPECT_DOUBLE_EQ(a.x() - b.x(), 1.1);
  EXPECT_DOUBLE_EQ(a.x() + b.x(), 2.0);  // half each
  // a softer stretch: length 1.05, gain 0.5: n gain = 1, so half of 0.05 goes
  Vec3 c(1.05, 0, 0), d(0, 0, 0);
  xpbd_distance(c, d, 1, 1, 1.0, 0.5, true);
  EXPECT_NEAR(c.x() - d.x(), 1.025, 1e-15);
  EXPECT_NEAR(c.x(), 1.0375, 1e-15);
}

TEST(XpbdDistance, APinnedEndStaysAndADisabledSpringKeepsOnlyTheLimit) {
  Vec3 a(0, 3, 0), b(0, 0, 0);
  xpbd_distance(a, b, 1, 0, 2.0, 1e9, true);  // b pinned: a goes all the way, to rest
  EXPECT_EQ(b, Vec3(0, 0, 0));
  EXPECT_NEAR(a.y(), 2.0, 1e-8);
  Vec3 c(0, 1.05, 0), d(0, 0, 0);
  xpbd_distance(c, d, 1, 1, 1.0, 1e9, false);  // not compliant: 1.05 is within the limit
  EXPECT_EQ(c.y(), 1.05);
  Vec3 e(0, 1.5, 0), f(0, 0, 0);
  xpbd_distance(e, f, 1, 1, 1.0, 0.0, false);
  EXPECT_DOUBLE_EQ(e.y() - f.y(), 1.1);
}

// A collider's friction under xpbd: the verlet solver's share of the
// sliding per second, taken of the way along the surface only (the mass
// leaves the shape in full); the verlet solver's takes it of the whole way.
TEST(XpbdColliders, FrictionTakesTheVerletShareOfTheSlidingPerSecond) {
  SimParams p;
  p.simulation_steps = 8;  // damping_steps 30: the verlet solver's steps
  EXPECT_NEAR(p.friction_per_step(0.3), 1.0 - std::pow(0.7, 30.0 / 8.0), 1e-12);
  EXPECT_EQ(p.friction_per_step(0.0), 0.0);
  EXPECT_EQ(p.friction_per_step(1.0), 1.0);
  p.simulation_steps = 30;
  EXPECT_EQ(p.friction_per_step(0.3), 0.3);
  // a mass 1 cm into the plane y = 0, its way to the surface 10 cm along it
  const Vec3 last(0.0, 0.01, 0.0), target(0.1, 0.0, 0.0), up(0.0, 1.0, 0.0);
  test::expect_near(friction_response(last, target, up, {0.5, true}), Vec3(0.05, 0.0, 0.0), 1e-15);
  test::expect_near(friction_response(last, target, up, {0.5}), Vec3(0.05, 0.005, 0.0), 1e-15);
  // the plane's response under each, for a mass that crossed it
  Plane floor;
  floor.friction = 0.5;
  const Vec3 below(0.1, -0.01, 0.0);
  test::expect_near(collide_plane(floor, below, last, {0.5, true}), Vec3(0.05, surface_offset, 0.0), 1e-15);
  test::expect_near(collide_plane(floor, below, last), Vec3(0.05, 0.005 + 0.5 * surface_offset, 0.0), 1e-15);
}

TEST(XpbdContact, PushesApartToTheDistanceAndFrictionStopsSliding) {
  Vec3 pi(0, 0.01, 0), pj(0, 0, 0);
  const Vec3 pi0 = pi, pj0 = pj;
  EXPECT_TRUE(xpbd_contact(pi, pj, pi0, pj0, 1, 1, 0.03, 0.0));
  EXPECT_NEAR(pi.y(), 0.02, 1e-15);
  EXPECT_NEAR(pj.y(), -0.01, 1e-15);
  EXPECT_FALSE(xpbd_contact(pi, pj, pi0, pj0, 1, 1, 0.02, 0.0));  // apart: untouched
  EXPECT_NEAR(pi.y(), 0.02, 1e-15);
  // sliding along x relative to each other while touching; friction 1 takes
  // all of the sliding across their line away, and none along it
  const Vec3 qi0(0, 0.01, 0), qj0(0, 0, 0);
  Vec3 qi(0.01, 0.01, 0), qj(-0.005, 0, 0);
  const Vec3 normal = (qi - qj).normalized();
  xpbd_contact(qi, qj, qi0, qj0, 1, 1, 0.03, 1.0);
  const Vec3 slide = (qi - qi0) - (qj - qj0);
  EXPECT_NEAR((slide - slide.dot(normal) * normal).norm(), 0.0, 1e-15);
  EXPECT_GT(slide.dot(normal), 0.0);
  // a pinned mass is not moved
  Vec3 ri(0, 0.01, 0), rj(0, 0, 0);
  xpbd_contact(ri, rj, ri, rj, 1, 0, 0.03, 0.5);
  EXPECT_EQ(rj, Vec3(0, 0, 0));
  EXPECT_NEAR(ri.y(), 0.03, 1e-15);
}

TEST(XpbdContactRule, TakesTwiceTheThicknessOrNinetyPercentOfTheSpacing) {
  Scene s = shipped_scene("selfCollision.json");
  EXPECT_DOUBLE_EQ(xpbd_contact_rule(build_cloth_model(s.cloth)).distance, 2 * 0.0095);
  s.cloth.thickness = 0.001;
  const XpbdContactRule thin = xpbd_contact_rule(build_cloth_model(s.cloth));
  EXPECT_DOUBLE_EQ(thin.distance, 0.9 / 49);
  EXPECT_DOUBLE_EQ(thin.max_move, 0.45 / 49);
}

// Every pair i < j of a 17-wide cloth within `reach` but grid neighbours, by hand.
std::vector<std::pair<int, int>> near_pairs_by_hand(const ClothState& state, double reach) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < state.particle_count(); ++i)
    for (int j = i + 1; j < state.particle_count(); ++j) {
      const bool grid_neighbours = std::abs(i % 17 - j % 17) <= 1 && std::abs(i / 17 - j / 17) <= 1;
      const Vec3 d = state.get(i) - state.get(j);
      if (!grid_neighbours && d.x() * d.x() + d.y() * d.y() + d.z() * d.z() < reach * reach)
        pairs.emplace_back(i, j);
    }
  return pairs;
}

ClothModel neighbour_test_cloth() {
  Scene s = shipped_scene("selfCollision.json");
  s.cloth.num_width_points = 17;
  s.cloth.num_height_points = 13;
  return build_cloth_model(s.cloth);
}

// Every mass into a box a few contact distances wide: many pairs, many cells.
void crumple(ClothState& state) {
  for (int i = 0; i < state.particle_count(); ++i)
    state.set(i, 0.08 * Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)));
}

// Every mass moved by at most `most` (up to most / sqrt(3) along each axis), each its own way.
void jiggle(ClothState& state, double most) {
  for (int i = 0; i < state.particle_count(); ++i)
    state.set(i, state.get(i) + most / std::sqrt(3.0) *
                                    Vec3(std::sin(5.1 * i), std::cos(3.7 * i), std::sin(2.3 * i + 2)));
}

// A crumpled cloth's neighbour list against every pair tested by hand: all
// pairs i < j within distance + margin but grid neighbours, in (i, j) order,
// each at min(distance, its rest distance); and the list the steps give when
// two or three threads share the masses is the same.
TEST(XpbdNeighbours, TheListHoldsEveryNearPairInOrderForAnyThreadCount) {
  const ClothModel model = neighbour_test_cloth();
  ClothState state = model.initial_state();
  const XpbdContactRule rule = xpbd_contact_rule(model);
  crumple(state);
  const std::vector<std::pair<int, int>> expected = near_pairs_by_hand(state, rule.distance + rule.margin);
  std::vector<std::uint8_t> near(model.particle_count, 0);
  for (const auto& [i, j] : expected) near[i] = near[j] = 1;
  ASSERT_GT(expected.size(), 500u);
  for (int threads = 1; threads <= 3; ++threads) {
    XpbdWorkspace ws;
    xpbd::place_cells(model, state, rule, 0.0, ws, threads);
    for (int t = 0; t < threads; ++t) {
      const Range r = share_of(model.particle_count, t, threads);
      xpbd::find_cells(state, ws, r.begin, r.end);
    }
    xpbd::sort_by_cell(model, state, ws);
    // chunks of 7 entries to the threads in a jumbled order, as a team's
    // free threads take them (a chunk may start or end within a cell)
    for (int chunk = 0, begin = 0; begin < model.particle_count; ++chunk, begin += 7)
      xpbd::find_pairs(rule, ws, (chunk * chunk + 1) % threads, begin,
                       std::min(model.particle_count, begin + 7));
    xpbd::gather_pairs(ws, threads);
    for (int t = 0; t < threads; ++t) {
      const Range r = xpbd::selection_share(ws, t, threads);
      xpbd::order_pairs(ws, r.begin, r.end);
    }
    xpbd::finish_search(ws);
    ws.thread_selected.resize(threads);
    for (int t = threads - 1; t >= 0; --t)
      xpbd::select_share(model, state, rule, ws, t, xpbd::selection_share(ws, t, threads));
    xpbd::join_selections(state, ws, threads);
    ASSERT_EQ(ws.pair_i.size(), expected.size()) << threads << " threads";
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const auto [i, j] = expected[k];
      ASSERT_EQ(ws.pair_i[k], i) << k;
      ASSERT_EQ(ws.pair_j[k], j) << k;
      EXPECT_EQ(ws.pair_distance[k],
                std::min(rule.distance, (model.rest_position[i] - model.rest_position[j]).norm()));
    }
    EXPECT_EQ(ws.has_neighbours, near);
  }
  XpbdWorkspace one;  // the one-call build gives it too
  xpbd::build_neighbours(model, state, rule, one);
  EXPECT_EQ(one.pair_i.size(), expected.size());
  EXPECT_TRUE(one.built);
}

// A search reaching the slack farther, then every mass moved by up to a
// quarter of the slack: the list made from its candidates is the list a
// new search finds, and the candidates stop holding once masses move apart
// by more than the slack, or the rule changes.
TEST(XpbdNeighbours, ListsFromASearchWithSlackAreTheListsOfANewSearch) {
  const ClothModel model = neighbour_test_cloth();
  ClothState state = model.initial_state();
  const XpbdContactRule rule = xpbd_contact_rule(model);
  ASSERT_DOUBLE_EQ(rule.slack, 0.5 * rule.margin);
  crumple(state);
  XpbdWorkspace reused;
  xpbd::build_neighbours(model, state, rule, reused, rule.slack);
  jiggle(state, 0.25 * rule.slack);
  ASSERT_TRUE(xpbd::candidates_still_valid(model, state, rule, reused));
  xpbd::select_pairs(model, state, rule, reused);
  XpbdWorkspace fresh;
  xpbd::build_neighbours(model, state, rule, fresh);
  ASSERT_GT(fresh.pair_i.size(), 500u);
  EXPECT_LT(fresh.pair_i.size(), reused.candidate_j.size());
  EXPECT_EQ(reused.pair_i, fresh.pair_i);
  EXPECT_EQ(reused.pair_j, fresh.pair_j);
  EXPECT_EQ(reused.pair_distance, fresh.pair_distance);
  EXPECT_EQ(reused.has_neighbours, fresh.has_neighbours);
  EXPECT_EQ(reused.searches, 1u);
  EXPECT_EQ(reused.builds, 2u);
  XpbdContactRule wider = rule;
  wider.distance *= 1.5;
  EXPECT_FALSE(xpbd::candidates_still_valid(model, state, wider, reused));
  state.set(7,
            state.get(7) + Vec3(0.75 * rule.slack, 0.0, 0.0));  // 7 and 9: 1.5 slack relative to each other
  state.set(9, state.get(9) - Vec3(0.75 * rule.slack, 0.0, 0.0));
  EXPECT_FALSE(xpbd::candidates_still_valid(model, state, rule, reused));
}

// A search reaching the slack farther, then masses moved past half the
// slack in three mends (every mass a little first; one mass onto a mass of
// the same mend, one onto a mass mended before, and a mended mass moved
// again): after each mend the list made from the candidates is the list a
// new search finds. Too many masses moved, or a search without slack, is
// left to a search.
TEST(XpbdNeighbours, MendedCandidatesGiveTheListsOfANewSearch) {
  const ClothModel model = neighbour_test_cloth();
  ClothState state = model.initial_state();
  const XpbdContactRule rule = xpbd_contact_rule(model);
  const int n = model.particle_count;
  crumple(state);
  XpbdWorkspace ws;
  xpbd::build_neighbours(model, state, rule, ws, rule.slack);
  jiggle(state, 0.25 * rule.slack);
  struct Moves {
    std::vector<int> masses;
    int onto, next_to;
  };
  const Moves moves[] = {{{3, 40, 41, 77, 150}, 3, 150}, {{41, 90, 151, 200}, 90, 40}, {{3, 12, 41}, 12, 77}};
  for (const Moves& m : moves) {
    for (int i : m.masses)
      state.set(i, state.get(i) + Vec3(1.5 * rule.slack, -0.5 * rule.slack, 0.25 * rule.slack * (i % 3)));
    state.set(m.onto, state.get(m.next_to) + Vec3(0.0, 0.5 * rule.distance, 0.0));
    ASSERT_FALSE(xpbd::candidates_still_valid(model, state, rule, ws));
    ASSERT_TRUE(xpbd::mend_candidates(model, state, rule, ws));
    EXPECT_TRUE(xpbd::candidates_still_valid(model, state, rule, ws));
    xpbd::select_pairs(model, state, rule, ws);
    XpbdWorkspace fresh;
    xpbd::build_neighbours(model, state, rule, fresh);
    ASSERT_GT(fresh.pair_i.size(), 500u);
    EXPECT_EQ(ws.pair_i, fresh.pair_i);
    EXPECT_EQ(ws.pair_j, fresh.pair_j);
    EXPECT_EQ(ws.pair_distance, fresh.pair_distance);
    EXPECT_EQ(ws.has_neighbours, fresh.has_neighbours);
    // a mended mass's candidates are those within the search's reach at the candidates_at
    const double reach = rule.distance + rule.margin + rule.slack;
    for (int i : m.masses)
      for (std::size_t k = ws.pair_start[i]; k < ws.pair_start[i + 1]; ++k) {
        const int j = ws.candidate_j[k];
        const Vec3 d(ws.candidates_at[0][i] - ws.candidates_at[0][j],
                     ws.candidates_at[1][i] - ws.candidates_at[1][j],
                     ws.candidates_at[2][i] - ws.candidates_at[2][j]);
        EXPECT_LT(d.norm(), reach) << i << " " << j;
      }
  }
  EXPECT_EQ(ws.mends, 3u);
  EXPECT_EQ(ws.searches, 1u);
  // mended candidates: the next search reaches the slack mid-frame too
  EXPECT_EQ(xpbd::search_slack(state, ws, rule, false), rule.slack);
  ClothState far = state;  // every mass moved: a search costs less
  for (int i = 0; i < n; ++i) far.set(i, far.get(i) + Vec3(0.0, 0.0, i % 2 ? rule.slack : -rule.slack));
  EXPECT_FALSE(xpbd::mend_candidates(model, far, rule, ws));
  XpbdWorkspace no_slack;
  xpbd::build_neighbours(model, state, rule, no_slack);
  state.set(3, state.get(3) + Vec3(1.5 * rule.slack, 0.0, 0.0));
  EXPECT_FALSE(xpbd::mend_candidates(model, state, rule, no_slack));
  EXPECT_EQ(xpbd::search_slack(state, no_slack, rule, false), 0.0);  // none mended since its search
  EXPECT_EQ(xpbd::search_slack(state, no_slack, rule, true), 0.0);   // a mass moved 1.5 slack since the list
  state.set(3, state.get(3) - Vec3(1.5 * rule.slack, 0.0, 0.0));
  EXPECT_EQ(xpbd::search_slack(state, no_slack, rule, true),
            rule.slack);  // nothing since: a frame reaches it
}

// Whether (i, j) is listed, in the list's own pairs or the pairs updates added.
int times_listed(const XpbdWorkspace& ws, int i, int j) {
  int times = 0;
  for (std::size_t k = 0; k < ws.pair_i.size(); ++k) times += ws.pair_i[k] == i && ws.pair_j[k] == j;
  for (std::size_t k = 0; k < ws.added.i.size(); ++k) times += ws.added.i[k] == i && ws.added.j[k] == j;
  return times;
}

// A search's list, then a few masses moved past half the margin and the
// rest a little: the update finds the moved masses' pairs again, at their
// new built_at, so every pair within distance + margin at the masses'
// built_at is listed once, the added pairs in order, the list holds again,
// and a second update builds on the first. Too many masses moved, or a list
// not made by a search, is left to a search.
TEST(XpbdNeighbours, AnUpdateFindsTheMovedMassesPairsAgain) {
  const ClothModel model = neighbour_test_cloth();
  ClothState state = model.initial_state();
  const XpbdContactRule rule = xpbd_contact_rule(model);
  const int n = model.particle_count;
  crumple(state);
  XpbdWorkspace ws;
  xpbd::build_neighbours(model, state, rule, ws);
  // each update: a few masses by 1.5 margins, one of them onto a mass of
  // the same update (3 onto 150), then onto one of the update before (90 onto 40)
  struct Moves {
    std::vector<int> masses;
    int onto, next_to;
  };
  const Moves first_moves{{3, 40, 41, 77, 150}, 3, 150}, second_moves{{41, 90, 151}, 90, 40};
  for (const Moves& moves : {first_moves, second_moves}) {
    jiggle(state, 0.25 * rule.margin);
    for (int i : moves.masses)
      state.set(i, state.get(i) + Vec3(1.5 * rule.margin, -0.5 * rule.margin, 0.25 * rule.margin * (i % 3)));
    state.set(moves.onto, state.get(moves.next_to) + Vec3(0.0, 0.5 * rule.distance, 0.0));
    ASSERT_FALSE(xpbd::neighbours_still_valid(state, ws, rule));
    ASSERT_TRUE(xpbd::update_neighbours(model, state, rule, ws));
    EXPECT_TRUE(xpbd::neighbours_still_valid(state, ws, rule));
    for (int i : moves.masses)
      EXPECT_EQ(Vec3(ws.built_at[0][i], ws.built_at[1][i], ws.built_at[2][i]), state.get(i));
    EXPECT_EQ(times_listed(ws, std::min(moves.onto, moves.next_to), std::max(moves.onto, moves.next_to)), 1);
    ClothState at = state;  // every mass at its built_at
    for (int axis = 0; axis < 3; ++axis) at.position[axis] = ws.built_at[axis];
    const std::vector<std::pair<int, int>> near = near_pairs_by_hand(at, rule.distance + rule.margin);
    std::size_t listed_near = 0;
    for (const auto& [i, j] : near) {
      ASSERT_EQ(times_listed(ws, i, j), 1) << i << " " << j;
      EXPECT_EQ(ws.has_neighbours[i], 1);
      ++listed_near;
    }
    EXPECT_GT(listed_near, 500u);
    for (const auto& [i, j] : near_pairs_by_hand(state, rule.distance))  // every contact now
      EXPECT_EQ(times_listed(ws, i, j), 1) << i << " " << j;
    ASSERT_FALSE(ws.added.i.empty());
    for (std::size_t k = 1; k < ws.added.i.size(); ++k)
      EXPECT_LT(std::pair(ws.added.i[k - 1], ws.added.j[k - 1]), std::pair(ws.added.i[k], ws.added.j[k]));
  }
  EXPECT_EQ(ws.updates, 2u);
  EXPECT_EQ(ws.searches, 1u);
  ClothState far = state;  // every mass moved: a search costs less
  for (int i = 0; i < n; ++i) far.set(i, far.get(i) + Vec3(0.0, 0.0, i % 2 ? rule.margin : -rule.margin));
  EXPECT_FALSE(xpbd::update_neighbours(model, far, rule, ws));
  EXPECT_EQ(ws.updates, 2u);
  xpbd::select_pairs(model, state, rule, ws);  // a list without a search: its grid is elsewhere
  EXPECT_TRUE(ws.added.i.empty());
  state.set(3, state.get(3) + Vec3(rule.margin, 0.0, 0.0));
  EXPECT_FALSE(xpbd::update_neighbours(model, state, rule, ws));
}

// Masses spread over a kilometre, a few of them not finite: the grid's cells
// grow so the box holds at most 8 a mass, and the list is still every near
// pair (none with a mass that is not finite).
TEST(XpbdNeighbours, AWideOrBrokenCloudGrowsTheCellsAndMissesNoPair) {
  const ClothModel model = neighbour_test_cloth();
  ClothState state = model.initial_state();
  const XpbdContactRule rule = xpbd_contact_rule(model);
  const int n = model.particle_count;
  for (int i = 0; i < n; ++i)  // clumps of masses near points up to 1 km apart
    state.set(i, Vec3(1000.0 * (i % 5) / 4, 0.0, 0.0) +
                     0.05 * Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)));
  state.set(3, Vec3(std::nan(""), 0.0, 0.0));
  state.set(8, Vec3(0.0, std::numeric_limits<double>::infinity(), 0.0));
  const std::vector<std::pair<int, int>> expected = near_pairs_by_hand(state, rule.distance + rule.margin);
  ASSERT_GT(expected.size(), 100u);
  XpbdWorkspace ws;
  xpbd::build_neighbours(model, state, rule, ws);
  EXPECT_GT(ws.cell_size, rule.distance + rule.margin);
  EXPECT_LE(double(ws.grid_cells[0]) * ws.grid_cells[1] * ws.grid_cells[2], 8.0 * n + 64);
  ASSERT_EQ(ws.pair_i.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(ws.pair_i[k], expected[k].first) << k;
    ASSERT_EQ(ws.pair_j[k], expected[k].second) << k;
  }
  EXPECT_EQ(ws.has_neighbours[3], 0);
  EXPECT_EQ(ws.has_neighbours[8], 0);
}

// pinned2 at 13 x 11, pinned at its top corners: a cloth small enough to sweep by hand.
Scene small_sweep_scene() {
  Scene s = shipped_scene("pinned2.json");
  s.cloth.num_width_points = 13;
  s.cloth.num_height_points = 11;
  s.cloth.pinned = {{0, 0}, {12, 0}};
  return s;
}

// Every colour sweep against xpbd_distance over the same springs, one by
// one: the compliant step, and the limit alone (gain 0), where rows whose
// springs are all within the limit are left as they are.
TEST(XpbdSweeps, EachColourGivesAPlainLoopsBits) {
  const Scene s = small_sweep_scene();
  const ClothModel model = build_cloth_model(s.cloth);
  ClothState start = model.initial_state();
  for (int i = 0; i < model.particle_count; ++i)  // every spring off its rest length
    start.set(
        i, start.get(i) * 1.08 + Vec3(0.003 * std::sin(i), 0.002 * std::cos(3 * i), 0.004 * std::sin(7 * i)));
  for (int i = 4 * 13; i < 7 * 13; ++i) start.set(i, model.rest_position[i]);  // rows 4-6 at rest
  for (int i = 7 * 13; i < 10 * 13;
       ++i)  // rows 7-9 stretched along x 30%: every spring along them past the limit
    start.set(i, Vec3(0.5 + 1.3 * (start.get(i).x() - 0.5), start.get(i).y(), start.get(i).z()));
  start.spring_alive[2][40] = 0.0f;  // one torn spring
  const sweeps::ConstraintGains compliant = sweeps::constraint_gains(model, s.params);
  const sweeps::ConstraintGains limit_only{};
  for (const sweeps::ConstraintGains& gains : {compliant, limit_only}) {
    ClothState state = start;
    int moved = 0;
    for (int f = 0; f < spring_family_count; ++f) {
      const SpringFamily& fam = model.spring_families[f];
      for (int colour = 0; colour < 2; ++colour) {
        ClothState plain = state;
        for (int a = 0; a < model.particle_count; ++a) {
          if (fam.exists[a] == 0.0 || state.spring_alive[f][a] == 0.0f) continue;
          const int y = a / 13;
          const int chain = fam.dy == 0 ? a / std::abs(fam.dx) : y / std::abs(fam.dy);
          if ((chain & 1) != colour) continue;
          const int b = static_cast<int>(a - fam.offset);
          Vec3 pa = plain.get(a), pb = plain.get(b);
          xpbd_distance(pa, pb, model.free_weight[a], model.free_weight[b], fam.rest_length[a], gains.gain,
                        gains.compliant[f]);
          plain.set(a, pa);
          plain.set(b, pb);
        }
        // in two shares, as two threads take them, cut at an odd row (its
        // first slot odd: a colour's run of two slots may start before it)
        const sweeps::RowSpan rows = sweeps::family_rows(model, f);
        const ClothState before = state;
        sweeps::sweep_family_colour(model, gains, state, f, colour, rows.begin, 5);
        sweeps::sweep_family_colour(model, gains, state, f, colour, 5, rows.end);
        for (int i = 0; i < model.particle_count; ++i) {
          ASSERT_EQ(state.get(i), plain.get(i))
              << "family " << f << " colour " << colour << " mass " << i << " gain " << gains.gain;
          moved += state.get(i) != before.get(i);
        }
      }
    }
    EXPECT_GT(moved, 100) << "gain " << gains.gain;  // the stretched rows were projected
  }
}

// The sweeps' blocks and bands: every row's springs in exactly one of
// them, and no mass in the springs of two blocks, nor of two bands (a
// spring from row r reaches row r - 2 at most), so the threads may sweep
// them at once.
TEST(XpbdSweeps, BlocksAndBandsCoverTheRowsOnceAndShareNoMass) {
  for (const int rows : {5, 47, 48, 50, 96, 200, 401, 1000}) {
    ClothSpec cloth = small_sweep_scene().cloth;
    cloth.num_width_points = 4;
    cloth.num_height_points = rows;
    cloth.pinned.clear();
    const ClothModel model = build_cloth_model(cloth);
    const int blocks = sweeps::sweep_block_count(model);
    // as many blocks of at least 24 rows as a power of two up to 16 allows
    EXPECT_EQ(blocks, rows >= 384 ? 16 : rows >= 192 ? 8 : rows >= 96 ? 4 : rows >= 48 ? 2 : 1) << rows;
    std::vector<int> owners(rows, 0);
    std::vector<sweeps::RowSpan> parts;
    for (int k = 0; k < blocks; ++k) parts.push_back(sweeps::sweep_block(model, k));
    for (int k = 0; k + 1 < blocks; ++k) parts.push_back(sweeps::sweep_band(model, k));
    for (const sweeps::RowSpan& part : parts)
      for (int row = part.begin; row < part.end; ++row) ++owners[row];
    for (int row = 0; row < rows; ++row) EXPECT_EQ(owners[row], 1) << rows << " row " << row;
    // the rows of masses a part's springs move: [begin - 2, end)
    const auto apart = [](sweeps::RowSpan a, sweeps::RowSpan b) {
      return a.end <= b.begin - 2 || b.end <= a.begin - 2;
    };
    for (int k = 0; k + 1 < blocks; ++k) {
      EXPECT_TRUE(apart(sweeps::sweep_block(model, k), sweeps::sweep_block(model, k + 1)))
          << rows << " " << k;
      if (k + 2 < blocks) {
        EXPECT_TRUE(apart(sweeps::sweep_band(model, k), sweeps::sweep_band(model, k + 1)))
            << rows << " " << k;
      }
    }
  }
}

// Four limit-only sweeps over a cloth stretched in its last rows, the later
// ones told which rows the earlier moved (RowTouches): the bits of four
// full sweeps, each sweep still finding springs past the limit, and the
// rows far from the stretched ones never checked again, so never moved.
TEST(XpbdSweeps, LaterLimitSweepsCheckOnlyMovedRowsAndKeepTheBits) {
  const ClothModel model = build_cloth_model(small_sweep_scene().cloth);
  ClothState full = model.initial_state();
  for (int i = 8 * 13; i < model.particle_count; ++i) {  // rows 8-10 stretched along x 15%, the rest at rest
    const Vec3 p = full.get(i);
    full.set(i, Vec3(0.5 + 1.15 * (p.x() - 0.5), p.y(), p.z()));
  }
  ClothState tracked = full;
  std::vector<std::uint64_t> touched_at(model.num_height_points, 0);
  sweeps::RowTouches touches{touched_at.data(), 1, true};
  const sweeps::ConstraintGains limit_only{};
  for (int sweep = 0; sweep < 4; ++sweep) {
    const ClothState before = full;
    int far_past = 0;
    for (int f = 0; f < spring_family_count; ++f) {
      const sweeps::RowSpan rows = sweeps::family_rows(model, f);
      for (int colour = 0; colour < 2; ++colour) {
        far_past += sweeps::sweep_family_colour(model, limit_only, full, f, colour, rows.begin, rows.end);
        sweeps::sweep_family_colour(model, limit_only, tracked, f, colour, rows.begin, rows.end, &touches);
      }
    }
    for (int i = 0; i < model.particle_count; ++i)
      ASSERT_EQ(tracked.get(i), full.get(i)) << sweep << " " << i;
    EXPECT_GT(far_past, 0) << sweep;
    int moved = 0;
    for (int i = 0; i < model.particle_count; ++i) moved += full.get(i) != before.get(i);
    EXPECT_GT(moved, 0) << sweep;
    touches.first = false;
    ++touches.sweep;
  }
  EXPECT_EQ(touched_at[10], 4u);
  for (int row = 0; row < 4; ++row) EXPECT_EQ(touched_at[row], 0u) << row;
}

// With no spring stretched and nothing touched, each mass follows the
// solver's damped Verlet prediction: v_k = keep v_(k-1) + g h^2, x_n = x_0 + sum v_k.
TEST(XpbdSolver, FreeFallFollowsItsIntegratorsClosedForm) {
  Scene s = as_xpbd(shipped_scene("pinned2.json"));
  s.cloth.pinned.clear();
  s.params.self_collision = SelfCollisionMode::off;
  Sim run(s);
  const Vec3 start = run.state.get(77);
  run.frames(90);  // one second
  // the damping is the scene's 0.2% per step of the verlet solver's 30 a frame, over 8 substeps
  const double keep = std::pow(1.0 - s.params.damping / 100.0, 30.0 / 8.0), h = s.params.dt(),
               g = s.params.gravity.y();
  double v = 0.0, fall = 0.0;
  for (std::uint64_t k = 0; k < run.state.step_count; ++k) {
    v = keep * v + g * h * h;
    fall += v;
  }
  EXPECT_EQ(run.state.step_count, 720u);
  EXPECT_NEAR(run.state.get(77).y(), start.y() + fall, 1e-9);
  EXPECT_NEAR(run.state.get(77).x(), start.x(), 1e-9);
  // the damping keeps it short of 1/2 g t^2 = 4.9 m
  EXPECT_LT(-fall, 4.9);
}

TEST(XpbdSolver, PinsStayExactly) {
  Sim run(as_xpbd(shipped_scene("pinned4.json")));
  const ClothState start = run.state;
  run.frames(90);
  int pins = 0;
  for (int i = 0; i < run.model.particle_count; ++i) {
    if (!run.model.pinned[i]) continue;
    ++pins;
    EXPECT_EQ(run.state.get(i), start.get(i));
  }
  EXPECT_EQ(pins, 4);
}

double rms_distance(const ClothState& a, const ClothState& b, double* max_out) {
  double sum = 0.0, max = 0.0;
  for (int i = 0; i < a.particle_count(); ++i) {
    const double d = (a.get(i) - b.get(i)).norm();
    sum += d * d;
    max = std::max(max, d);
  }
  *max_out = max;
  return std::sqrt(sum / a.particle_count());
}

class XpbdDrape : public ::testing::TestWithParam<const char*> {};

TEST_P(XpbdDrape, RestsWithinOneAndAHalfCentimetresOfTheVerletDrape) {
  Sim verlet(shipped_scene(GetParam())), xpbd(as_xpbd(shipped_scene(GetParam())));
  verlet.seconds(4.0);
  xpbd.seconds(4.0);
  double max = 0.0;
  const double rms = rms_distance(verlet.state, xpbd.state, &max);
  EXPECT_LT(rms, 0.015);
  EXPECT_LT(max, 0.04);
  // the tethers hold it about as the verlet solver's Provot does (1.12 - 1.13)
  EXPECT_LE(max_stretch(xpbd.model, xpbd.state), 1.12);
}

INSTANTIATE_TEST_SUITE_P(PinnedScenes, XpbdDrape, ::testing::Values("pinned2.json", "pinned4.json"));

TEST(XpbdSolver, SphereDrapeMatchesTheVerletCentroidAndStaysOutside) {
  Sim verlet(shipped_scene("sphere.json")), xpbd(as_xpbd(shipped_scene("sphere.json")));
  verlet.seconds(4.0);
  xpbd.seconds(4.0);
  EXPECT_LT((centroid(verlet.state) - centroid(xpbd.state)).norm(), 0.01);
  // the limit's sweeps after the colliders pull a mass on the surface in a
  // little: within 2% of the thickness at rest
  const Sphere& sphere = xpbd.scene.colliders.spheres.at(0);
  for (int i = 0; i < xpbd.model.particle_count; ++i)
    EXPECT_GE((xpbd.state.get(i) - sphere.origin).norm(), sphere.radius - 0.02 * xpbd.model.thickness)
        << "mass " << i;
  // and it stays there, as the verlet drape does: the friction takes away
  // the same share of the sliding per second (with the assignment's share
  // per substep instead, it slid off the sphere by 16 s)
  verlet.seconds(12.0);
  xpbd.seconds(12.0);
  EXPECT_LT((centroid(verlet.state) - centroid(xpbd.state)).norm(), 0.01);
}

// The seed's own fold: no edge through a triangle in any frame of 2 s, and
// no spring past 1.12 of its rest length in any (the limit sweeps again
// where the contacts left one more than 1% past it; one sweep let 1.128 through).
TEST(XpbdSolver, SelfCollisionSceneNeverPassesThroughItself) {
  Sim run(as_xpbd(shipped_scene("selfCollision.json")));
  int worst = 0;
  double stretch = 0.0;
  for (int frame = 0; frame < 180; ++frame) {
    run.frames(1);
    worst = std::max(worst, count_edges_through_triangles(run.model, run.state));
    stretch = std::max(stretch, max_stretch(run.model, run.state));
  }
  EXPECT_EQ(worst, 0);
  EXPECT_LE(stretch, 1.12);
  // it did fold: the cloth lies low, in layers closer than its height
  EXPECT_LT(centroid(run.state).y(), 0.2);
}

// A thin cloth (2 thickness a fifth of the spacing) holds too: the rule takes 0.9 spacing.
TEST(XpbdSolver, AThinClothFoldsWithoutPassingThroughItself) {
  Scene s = as_xpbd(shipped_scene("selfCollision.json"));
  s.cloth.num_width_points = s.cloth.num_height_points = 30;
  s.cloth.thickness = 0.1 / 29;
  Sim run(s);
  int worst = 0;
  for (int frame = 0; frame < 180; ++frame) {
    run.frames(1);
    worst = std::max(worst, count_edges_through_triangles(run.model, run.state));
  }
  EXPECT_EQ(worst, 0);
}

// At rest a frame makes one list, from the candidates of an earlier search.
TEST(XpbdSolver, ANeighbourListIsMadeOncePerFrameAtRestWithoutASearch) {
  Sim run(as_xpbd(shipped_scene("pinned2.json")));
  run.seconds(4.0);
  const std::uint64_t lists = run.ws.xpbd.builds, searches = run.ws.xpbd.searches;
  run.frames(10);
  EXPECT_EQ(run.ws.xpbd.builds - lists, 10u);
  EXPECT_EQ(run.ws.xpbd.searches - searches, 0u);
}

// Every shipped scene steps under xpbd: finite, outside its static spheres
// (within 3% of the thickness: a cloth caught landing on a sphere at 1 s
// has masses 0.2 mm inside, the limit's sweeps pulling them in) and
// planes, springs within 1.15 (a sphere caught mid-fall at 1 s: 1.14).
class XpbdShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(XpbdShippedScene, StepsForASecondFiniteAndOutsideItsSpheres) {
  Sim run(as_xpbd(shipped_scene(GetParam())));
  run.seconds(1.0);
  EXPECT_TRUE(all_finite(run.state));
  EXPECT_LE(max_stretch(run.model, run.state), 1.15);
  for (const Sphere& sphere : run.scene.colliders.spheres) {
    if (sphere.motion.moves()) continue;
    for (int i = 0; i < run.model.particle_count; ++i)
      EXPECT_GE((run.state.get(i) - sphere.origin).norm(), sphere.radius - 0.03 * run.model.thickness);
  }
  for (const Plane& plane : run.scene.colliders.planes) {
    if (plane.motion.moves()) continue;
    for (int i = 0; i < run.model.particle_count; ++i)
      EXPECT_GE((run.state.get(i) - plane.point).dot(plane.normal), -1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(All, XpbdShippedScene,
                         ::testing::Values("pinned2.json", "pinned4.json", "plane.json", "sphere.json",
                                           "selfCollision.json", "box.json", "capsule.json", "mesh.json",
                                           "movingSphere.json", "spinningBox.json", "tear.json", "wind.json",
                                           "together.json", "twoSpheres.json", "tiltedPlane.json"));

TEST(XpbdSolver, SameBitsEachRun) {
  Sim a(as_xpbd(shipped_scene("selfCollision.json"))), b(as_xpbd(shipped_scene("selfCollision.json")));
  a.frames(60);
  b.frames(60);
  EXPECT_EQ(state_hash(a.state), state_hash(b.state));
}

// The springs are shared by rows, the contacts run on one thread: the
// thread count changes nothing, on a fold with contacts and with tethers.
TEST(XpbdSolver, OneTwoAndThreeThreadsGiveTheSameBits) {
  for (const char* name : {"selfCollision.json", "pinned2.json"}) {
    std::uint64_t hashes[3];
    for (int threads = 1; threads <= 3; ++threads) {
      Sim run(as_xpbd(shipped_scene(name)));
      run.options.threads = threads;
      run.frames(45);
      hashes[threads - 1] = state_hash(run.state);
    }
    EXPECT_EQ(hashes[0], hashes[1]) << name;
    EXPECT_EQ(hashes[0], hashes[2]) << name;
  }
}

// The seed's fold settling (its candidates mended where the pile creeps,
// from about 3.5 s on): one and two threads give the same bits, and no
// edge passes through a triangle.
TEST(XpbdSolver, MendedCandidatesKeepTheBitsAndTheLayersApart) {
  std::uint64_t hashes[2];
  for (int threads = 1; threads <= 2; ++threads) {
    Sim run(as_xpbd(shipped_scene("selfCollision.json")));
    run.options.threads = threads;
    run.seconds(3.0);
    const std::uint64_t mends = run.ws.xpbd.mends;
    int worst = 0;
    for (int frame = 0; frame < 135; ++frame) {
      run.frames(1);
      worst = std::max(worst, count_edges_through_triangles(run.model, run.state));
    }
    EXPECT_GT(run.ws.xpbd.mends, mends + 20) << threads;
    EXPECT_EQ(worst, 0) << threads;
    hashes[threads - 1] = state_hash(run.state);
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

// pinned2.json's text with `keys` added at the top level
Scene pinned2_with(const std::string& keys, const std::string& source = "inline.json") {
  std::ifstream in(test::scene_dir() / "pinned2.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_scene("{" + keys + "," + text.substr(text.find('{') + 1), source);
}

TEST(XpbdScene, SolverKeyPicksTheSolverAndItsDefaultSteps) {
  const Scene s = pinned2_with(R"("solver": "xpbd")");
  EXPECT_EQ(s.params.solver, Solver::xpbd);
  EXPECT_EQ(s.params.simulation_steps, xpbd_min_substeps);
  EXPECT_EQ(s.params.damping_steps, 30);
  const Scene t = pinned2_with(R"("solver": "xpbd", "simulation_steps": 7)");
  EXPECT_EQ(t.params.simulation_steps, 7);
  EXPECT_EQ(t.params.damping_steps, 7);
  Scene u = pinned2_with(R"("self_friction": 0.5)");
  EXPECT_EQ(u.params.self_friction, 0.5);
  EXPECT_EQ(u.params.solver, Solver::verlet);
  EXPECT_EQ(u.params.simulation_steps, 30);
  use_solver(u, Solver::xpbd);
  EXPECT_EQ(u.params.simulation_steps, xpbd_min_substeps);
}

// The damping's conversion to the substep: within 16 ulps of std::pow for
// the shares a scene keeps per step (0.5 to 1, damping up to 50%), within
// 1e-13 of it below (the error of ln x grows with y ln x), exact at the ends.
TEST(XpbdScene, PortablePowIsWithinAFewUlpsOfPow) {
  for (double x = 0.001; x <= 1.0; x += 0.00731)
    for (double y : {0.01, 0.1, 0.5, 1.0 / 3.0, 1.5, 30.0 / 19.0, 3.75, 7.0, 30.0}) {
      const double ulps = x >= 0.5 ? 16.0 * std::numeric_limits<double>::epsilon() : 1e-13;
      EXPECT_NEAR(portable_pow(x, y), std::pow(x, y), ulps * std::pow(x, y)) << x << " ^ " << y;
    }
  EXPECT_EQ(portable_pow(0.998, 0.0), 1.0);
  EXPECT_EQ(portable_pow(1.0, 3.75), 1.0);
  EXPECT_EQ(portable_pow(0.0, 3.75), 0.0);
}

// A substep moves a mass at 4 m/s at most max_move = distance / 2: 4 / 90
// = 0.0444 m a frame over max_move, rounded up, at least 8.
TEST(XpbdScene, FineAndThinClothsGetMoreDefaultSubsteps) {
  ClothSpec cloth;  // 1 m, 50 x 50, thickness 0.0095: distance 0.019, max_move 0.0095: 4.7 -> 8
  EXPECT_EQ(xpbd_default_substeps(cloth, 90), 8);
  cloth.num_width_points = cloth.num_height_points = 200;
  cloth.thickness = 0.0095 * 50 / 200;  // distance 2 thickness = 0.00475 (0.9 / 199 = 0.00452 is less)
  EXPECT_EQ(xpbd_default_substeps(cloth, 90), 19);  // 0.0444 / 0.002375 = 18.7
  EXPECT_EQ(xpbd_default_substeps(cloth, 30), 57);  // 0.1333 / 0.002375 = 56.1
  cloth.thickness = 0.0;  // distance 0.9 / 199 = 0.004523, max_move 0.002261
  EXPECT_EQ(xpbd_default_substeps(cloth, 90), 20);  // 19.66
  Scene fine = test::shipped_scene("selfCollision.json");
  fine.cloth.num_width_points = fine.cloth.num_height_points = 200;
  fine.cloth.thickness = 0.0095 * 50 / 200;
  use_solver(fine, Solver::xpbd);
  EXPECT_EQ(fine.params.simulation_steps, 19);
  fine.sets_simulation_steps = true;  // a scene's own steps stay
  fine.params.simulation_steps = 7;
  use_solver(fine, Solver::xpbd);
  EXPECT_EQ(fine.params.simulation_steps, 7);
}

TEST(XpbdScene, AnUnknownSolverNamesTheFileAndKey) {
  try {
    pinned2_with(R"("solver": "implicit")", "bad.json");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "bad.json: solver: expected \"verlet\" or \"xpbd\", got string \"implicit\"");
  }
  EXPECT_THROW(pinned2_with(R"("solver": 1)"), SceneError);
  EXPECT_THROW(pinned2_with(R"("self_friction": 2)"), SceneError);
}

}  // namespace
}  // namespace clothsim
