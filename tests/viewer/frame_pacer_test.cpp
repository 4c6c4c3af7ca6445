// Wall-clock pacing without a window: displayed frames at a given rate, the
// stepping's cost given per simulated frame, counted against hand-computed totals.
#include "clothsim_viewer/frame_pacer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace clothsim;

namespace {

struct Played {
  long simulated = 0;
  std::vector<int> per_display;  // simulated frames in each displayed frame
};

// `displays` displayed frames, each `display_seconds` after the last plus the
// stepping it did, each simulated frame costing `step_cost` wall seconds.
Played play(FramePacer& pacer, int displays, double display_seconds, double frame_seconds,
            double step_cost = 0.0) {
  Played p;
  double stepping = 0.0;
  for (int d = 0; d < displays; ++d) {
    pacer.start_display_frame(display_seconds + stepping);
    int n = 0;
    stepping = 0.0;
    while (pacer.frame_due(frame_seconds, stepping)) {
      pacer.frame_simulated(frame_seconds);
      stepping += step_cost;
      ++n;
    }
    pacer.end_display_frame(frame_seconds, stepping);
    p.simulated += n;
    p.per_display.push_back(n);
  }
  return p;
}

}  // namespace

TEST(FramePacer, A60HzDisplayPlays90FramesPerSecondInRealTime) {
  FramePacer pacer;
  const Played p = play(pacer, 600, 1.0 / 60, 1.0 / 90);
  // 10 wall seconds at 90 frames/s: 900, one or two a displayed frame (1.5 on average)
  EXPECT_NEAR(p.simulated, 900, 1);
  for (int n : p.per_display) EXPECT_TRUE(n == 1 || n == 2) << n;
  EXPECT_EQ(pacer.dropped_seconds(), 0.0);
}

TEST(FramePacer, A144HzDisplayPlaysTheSameSimulatedTime) {
  FramePacer pacer;
  const Played p = play(pacer, 1440, 1.0 / 144, 1.0 / 90);
  EXPECT_NEAR(p.simulated, 900, 1);
  for (int n : p.per_display) EXPECT_TRUE(n == 0 || n == 1) << n;
}

TEST(FramePacer, TheSpeedScalesTheSimulatedTime) {
  for (const double speed : {0.125, 0.5, 2.0, 4.0}) {
    FramePacer pacer;
    pacer.set_speed(speed);
    const Played p = play(pacer, 600, 1.0 / 60, 1.0 / 90);
    EXPECT_NEAR(p.simulated, 900 * speed, 1) << speed;
  }
}

// The wall time play() let pass: each displayed frame's gap and the stepping before it.
double wall_of(const Played& p, int displays, double display_seconds, double step_cost) {
  double wall = displays * display_seconds;
  for (std::size_t d = 0; d + 1 < p.per_display.size(); ++d) wall += p.per_display[d] * step_cost;
  return wall;
}

TEST(FramePacer, ASlowMachineSlowsDownAndOwesNoMoreThanAFrame) {
  // each simulated frame costs 25 ms of stepping: the 40 ms budget runs two a
  // displayed frame, while the wall clock asks for five
  FramePacer pacer;
  const double frame = 1.0 / 90;
  const Played p = play(pacer, 200, 0.005, frame, 0.025);
  for (std::size_t d = 10; d < p.per_display.size(); ++d) EXPECT_EQ(p.per_display[d], 2) << d;
  EXPECT_LT(pacer.owed_seconds(), frame);
  EXPECT_TRUE(pacer.fell_behind());
  // every simulated second is accounted for: run, owed or dropped
  const double wall = wall_of(p, 200, 0.005, 0.025);
  EXPECT_NEAR(p.simulated * frame + pacer.owed_seconds() + pacer.dropped_seconds(), wall, 1e-9);
  // 2 frames (22 ms simulated) per 55 ms of wall: x0.40 of real time, steadily, not a spiral
  EXPECT_NEAR(p.simulated * frame / wall, 2 * frame / 0.055, 0.01);
}

TEST(FramePacer, SlowDrawingLeavesAsMuchTimeForStepping) {
  // 200 ms drawing (software GL) and 5 ms a simulated frame: about 33 frames
  // (164 ms) a displayed frame keep up with the wall clock. A fixed 40 ms
  // budget would run 8 and play at a quarter of real time.
  FramePacer pacer;
  const double frame = 1.0 / 90;
  const Played p = play(pacer, 100, 0.2, frame, 0.005);
  EXPECT_EQ(pacer.dropped_seconds(), 0.0);
  EXPECT_NEAR(pacer.budget_seconds(), 0.2, 1e-12);  // the wall gap less the stepping: the drawing
  EXPECT_GT(p.per_display.back(), 30);
  EXPECT_NEAR(p.simulated * frame + pacer.owed_seconds(), wall_of(p, 100, 0.2, 0.005), 1e-9);
}

TEST(FramePacer, ALongStallIsNotMadeUpFor) {
  FramePacer pacer;
  const double frame = 1.0 / 90;
  pacer.start_display_frame(3.0);  // the window was dragged for 3 s
  int n = 0;
  while (pacer.frame_due(frame, 0.0)) {
    pacer.frame_simulated(frame);
    ++n;
  }
  pacer.end_display_frame(frame, 0.0);
  EXPECT_EQ(n, 45);  // 0.5 s of it
  EXPECT_NEAR(pacer.dropped_seconds(), 2.5, 1e-12);
  pacer.reset();
  EXPECT_EQ(pacer.dropped_seconds(), 0.0);
  EXPECT_EQ(pacer.owed_seconds(), 0.0);
}

TEST(FramePacer, SpeedStepsThroughTheListAndStopsAtItsEnds) {
  FramePacer pacer;
  pacer.change_speed(+1);
  EXPECT_EQ(pacer.speed(), 2.0);
  pacer.change_speed(+1);
  pacer.change_speed(+1);
  EXPECT_EQ(pacer.speed(), 4.0);
  for (int k = 0; k < 3; ++k) pacer.change_speed(-1);
  EXPECT_EQ(pacer.speed(), 0.5);
  for (int k = 0; k < 9; ++k) pacer.change_speed(-1);
  EXPECT_EQ(pacer.speed(), 0.125);
  pacer.set_speed(0.3);  // off the list: the next step goes from the nearest, 0.25
  pacer.change_speed(+1);
  EXPECT_EQ(pacer.speed(), 0.5);
}

TEST(FramePacer, RefusesSpeedsThatAreNotPositive) {
  FramePacer pacer;
  for (const double bad : {0.0, -1.0, std::nan(""), double(INFINITY)})
    EXPECT_THROW(pacer.set_speed(bad), std::invalid_argument);
  EXPECT_EQ(pacer.speed(), 1.0);
}
