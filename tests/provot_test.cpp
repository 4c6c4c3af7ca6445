#include <gtest/gtest.h>

#include <random>

#include "clothsim/cloth_metrics.h"
#include "clothsim/step.h"
#include "clothsim/tearing.h"

namespace clothsim {
namespace {

// rest 1, stretched to 1.5: 0.4 over the 1.1 limit
TEST(Provot, BothFreeSplitTheCorrection) {
  Vec3 a(0, 0, 0), b(1.5, 0, 0);
  provot_correct(a, false, b, false, 1.0);
  EXPECT_NEAR(a.x(), 0.2, 1e-15);
  EXPECT_NEAR(b.x(), 1.3, 1e-15);
  EXPECT_NEAR((b - a).norm(), 1.1, 1e-15);
}

TEST(Provot, OnePinnedMovesOnlyTheFreeEnd) {
  Vec3 a(0, 0, 0), b(0, 1.5, 0);
  provot_correct(a, true, b, false, 1.0);
  EXPECT_EQ(a, Vec3(0, 0, 0));
  EXPECT_NEAR(b.y(), 1.1, 1e-15);
  Vec3 c(0, 0, 0), d(0, 0, 1.5);
  provot_correct(c, false, d, true, 1.0);
  EXPECT_EQ(d, Vec3(0, 0, 1.5));
  EXPECT_NEAR(c.z(), 0.4, 1e-15);
}

TEST(Provot, BothPinnedOrShortEnoughAreLeftAlone) {
  Vec3 a(0, 0, 0), b(1.5, 0, 0);
  provot_correct(a, true, b, true, 1.0);
  EXPECT_EQ(b, Vec3(1.5, 0, 0));
  Vec3 c(0, 0, 0), d(1.09, 0, 0);
  provot_correct(c, false, d, false, 1.0);
  EXPECT_EQ(d, Vec3(1.09, 0, 0));
  EXPECT_EQ(c, Vec3(0, 0, 0));
}

TEST(Provot, EnforcedOnEverySpringOfAStretchedCloth) {
  // A 2 x 2 cloth with one corner yanked away: after one pass no spring that
  // touches only the yanked mass's neighbourhood in order is past 1.1.
  ClothSpec spec;
  spec.num_width_points = 2;
  spec.num_height_points = 2;
  spec.pinned = {{0, 0}};
  const ClothModel model = build_cloth_model(spec);
  ClothState s = model.initial_state();
  s.set(3, {1.3, 1.0, 1.3});
  enforce_provot(model, s);
  EXPECT_EQ(s.get(0), model.rest_position[0]);
  // the last spring visited is exactly at its limit or shorter
  const std::size_t last = model.spring_count() - 1;
  const double len = (s.get(model.spring_a[last]) - s.get(model.spring_b[last])).norm();
  EXPECT_LE(len, 1.1 * model.spring_rest_length[last] + 1e-12);
  EXPECT_LT(max_stretch(model, s), 1.3);
}

// Three steps from `start` (no colliders, no self-collision) on one thread
// and on two: after each the two threads' Provot corrections are the one
// thread's, and check(step, corrections) holds. Whether the final states are
// bitwise equal, and the last step's corrections.
struct OneAndTwoThreads {
  bool same;
  int last_corrections;
};

template <class Check>
OneAndTwoThreads step_on_one_and_two_threads(const ClothModel& model, const ClothState& start,
                                             Check&& check) {
  SimParams params;
  params.self_collision = SelfCollisionMode::off;
  const Colliders none;
  ClothState one = start, two = start;
  StepWorkspace ws_one(model), ws_two(model);
  for (int k = 0; k < 3; ++k) {
    step(model, none, params, one, ws_one, {.threads = 1});
    step(model, none, params, two, ws_two, {.threads = 2});
    EXPECT_EQ(ws_two.carried.provot_corrections, ws_one.carried.provot_corrections);
    check(k, ws_two.carried.provot_corrections);
  }
  return {one == two, ws_one.carried.provot_corrections};
}

TEST(Provot, TwoThreadsGiveTheOneThreadBitsOnAStretchedCloth) {
  // Every spring 1.3x its rest length, jittered: Provot corrects nearly all of
  // them, where each correction depends on the ones before it along its chain
  // of springs. Two threads share each family's chains out (rows, columns,
  // diagonals: step.cpp's provot_family_part) once a step has corrected more
  // than 1 in 20 springs, on a square cloth and on wide and tall ones, where
  // the diagonals' shares are cut unevenly.
  for (const auto& [w, h] : {std::pair{40, 40}, std::pair{61, 29}, std::pair{23, 70}}) {
    ClothSpec spec;
    spec.num_width_points = w;  // 1,500 masses or more: the threaded path
    spec.num_height_points = h;
    spec.pinned = {{0, 0}, {w - 1, 0}};
    const ClothModel model = build_cloth_model(spec);
    ClothState stretched = model.initial_state();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    for (int i = 0; i < model.particle_count; ++i) {
      const Vec3 p = 1.3 * model.rest_position[i] + Vec3(jitter(rng), jitter(rng), jitter(rng));
      for (int axis = 0; axis < 3; ++axis)
        stretched.position[axis][i] = stretched.last_position[axis][i] = p[axis];
    }
    const OneAndTwoThreads run = step_on_one_and_two_threads(model, stretched, [&](int k, int corrections) {
      // more than 1 in 20 corrected: the next step's Provot is shared by the two threads
      if (k < 2) {
        EXPECT_GT(static_cast<std::size_t>(corrections) * 20, model.spring_count());
      }
    });
    EXPECT_TRUE(run.same) << w << " x " << h;
    // the first step's Provot had nearly every spring to correct
    std::size_t over = 0;
    for (std::size_t k = 0; k < model.spring_count(); ++k) {
      const double len = (stretched.get(model.spring_a[k]) - stretched.get(model.spring_b[k])).norm();
      over += len > 1.1 * model.spring_rest_length[k];
    }
    EXPECT_GT(over, model.spring_count() * 95 / 100);
  }
}

TEST(Provot, TwoThreadsShareOnlyTheRowsOfACalmLargeClothWithTheOneThreadBits) {
  // A cloth at rest with one mass in 50 knocked a third of a spacing aside:
  // a few percent of the springs past 1.1, below the 1 in 20 where every
  // family is shared, so two threads share only the families along rows
  // (10,000 masses or more: step.cpp's shared_rows_threshold) and one
  // thread sweeps the others between them.
  for (const auto& [w, h] : {std::pair{121, 90}, std::pair{90, 121}}) {
    ClothSpec spec;
    spec.num_width_points = w;
    spec.num_height_points = h;
    spec.pinned = {{0, 0}, {w - 1, 0}};
    const ClothModel model = build_cloth_model(spec);
    ClothState knocked = model.initial_state();
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> pick(0, 49);
    std::uniform_real_distribution<double> aside(-0.34, 0.34);
    const double spacing = spec.width / (w - 1);
    for (int i = 0; i < model.particle_count; ++i) {
      if (pick(rng) != 0) continue;
      for (int axis = 0; axis < 3; ++axis)
        knocked.position[axis][i] = knocked.last_position[axis][i] += aside(rng) * spacing;
    }
    const OneAndTwoThreads run = step_on_one_and_two_threads(model, knocked, [&](int, int corrections) {
      // calm: the next step shares only the rows
      EXPECT_LT(static_cast<std::size_t>(corrections) * 20, model.spring_count());
    });
    EXPECT_GT(run.last_corrections, 0) << w << " x " << h;
    EXPECT_GE(model.particle_count, 10000);
    EXPECT_TRUE(run.same) << w << " x " << h;
  }
}

// The step's sweep (64 slots tested at once, then only those that may be
// over, one by one, and the next spring along a corrected one's chain)
// against the plain loop over every intact spring in list order: the same
// corrections, the same bits. Cloths narrower than a vector and sizes that
// end inside one; a cloth stretched all over (nearly every spring
// corrected, each correction moving the next spring's end) and one with a
// few masses knocked aside; some springs torn.
TEST(Provot, TheSweepGivesThePlainLoopsBits) {
  for (const auto& [w, h] : {std::pair{5, 7}, std::pair{50, 50}, std::pair{37, 23}, std::pair{9, 61}}) {
    ClothSpec spec;
    spec.num_width_points = w;
    spec.num_height_points = h;
    spec.pinned = {{0, 0}, {w - 1, 0}};
    const ClothModel model = build_cloth_model(spec);
    const double spacing = spec.width / (w - 1);
    for (const bool stretched : {true, false}) {
      ClothState swept = model.initial_state();
      std::mt19937_64 rng(11);
      std::uniform_real_distribution<double> jitter(-0.05, 0.05), aside(-0.4, 0.4);
      std::uniform_int_distribution<int> pick(0, 9);
      for (int i = 0; i < model.particle_count; ++i) {
        Vec3 p = model.rest_position[i];
        if (stretched)
          p = 1.3 * p + spacing * Vec3(jitter(rng), jitter(rng), jitter(rng));
        else if (pick(rng) == 0)
          p += spacing * Vec3(aside(rng), aside(rng), aside(rng));
        swept.set(i, p);
      }
      for (int f = 0; f < spring_family_count; ++f)
        for (int a = f; a < model.particle_count; a += 13) swept.spring_alive[f][a] = 0.0f;
      std::vector<Vec3> plain(model.particle_count);
      for (int i = 0; i < model.particle_count; ++i) plain[i] = swept.get(i);
      for (int pass = 0; pass < 2; ++pass) {
        int corrected = 0;
        for (std::size_t k = 0; k < model.spring_count(); ++k) {
          if (!is_spring_alive(model, swept, k)) continue;
          const int a = model.spring_a[k], b = model.spring_b[k];
          const Vec3 d = plain[b] - plain[a];
          const double max_len = 1.1 * model.spring_rest_length[k];  // provot_correct's test
          corrected += d.x() * d.x() + d.y() * d.y() + d.z() * d.z() > max_len * max_len;
          provot_correct(plain[a], model.pinned[a], plain[b], model.pinned[b], model.spring_rest_length[k]);
        }
        EXPECT_EQ(enforce_provot(model, swept), corrected) << w << " x " << h << " pass " << pass;
        if (pass == 0) {
          EXPECT_GT(corrected, stretched ? static_cast<int>(model.spring_count()) / 2 : 0);
        }
      }
      bool same = true;
      for (int i = 0; i < model.particle_count; ++i) same &= swept.get(i) == plain[i];
      EXPECT_TRUE(same) << w << " x " << h << (stretched ? " stretched" : " knocked");
    }
  }
}

}  // namespace
}  // namespace clothsim
