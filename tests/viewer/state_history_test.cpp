// The history ring on its own: capacity by time and memory, order, dropping.
#include "clothsim_viewer/state_history.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clothsim;

TEST(StateHistory, CapacityIsTenSecondsOrWhatFitsIn256MiB) {
  // 90 frames/s: 10 s is 900 frames past the current one
  EXPECT_EQ(StateHistory::capacity(200'000, 90), 901u);
  // 4 MiB a frame (a 200 x 200 cloth is about 3 MB): memory decides, 64 frames
  EXPECT_EQ(StateHistory::capacity(std::size_t(4) << 20, 90), 64u);
  // never fewer than the current frame and one to go back to
  EXPECT_EQ(StateHistory::capacity(std::size_t(1) << 40, 90), 2u);
  EXPECT_EQ(StateHistory::capacity(100, 1), 11u);
}

TEST(StateHistory, KeepsTheNewestFramesInOrder) {
  StateHistory h;
  for (long f = 7; f < 17; ++f) h.push(f, 4).state.time = 0.5 * f;
  EXPECT_EQ(h.size(), 4u);
  EXPECT_EQ(h.first_frame(), 13);
  EXPECT_EQ(h.last_frame(), 16);
  for (long f = 13; f <= 16; ++f) EXPECT_EQ(h.at(f).state.time, 0.5 * f);
  EXPECT_FALSE(h.contains(12));
  EXPECT_FALSE(h.contains(17));
  h.drop_after(14);
  EXPECT_EQ(h.last_frame(), 14);
  h.push(15, 4);
  EXPECT_EQ(h.size(), 3u);
  h.clear();
  EXPECT_TRUE(h.empty());
}

TEST(StateHistory, RefusesAFrameThatDoesNotFollowTheNewest) {
  StateHistory h;
  h.push(3, 10);
  EXPECT_THROW(h.push(5, 10), std::logic_error);
  EXPECT_THROW(h.push(3, 10), std::logic_error);
}

TEST(StateHistory, CountsTheBytesOfItsArrays) {
  StateHistory h;
  HistoryEntry& e = h.push(0, 2);
  const std::size_t empty = e.bytes();
  for (int axis = 0; axis < 3; ++axis) {
    e.state.position[axis].resize(100);
    e.state.last_position[axis].resize(100);
  }
  e.state.spring_alive[0].resize(50);
  e.pinned.resize(100);
  EXPECT_EQ(e.bytes() - empty, 6 * 100 * sizeof(double) + 50 * sizeof(float) + 100);
  EXPECT_EQ(h.bytes(), e.bytes());
}
