// StageTeam: shares of a range, a team of the size asked for, serial
// sections once per barrier on one thread, and stage times booked once.
#include "clothsim/stage_team.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace clothsim {
namespace {

TEST(StageTeam, SharesCutAtMultiplesOfEightAndCoverTheRange) {
  // 100 / 3 = 33.3 -> 32, 200 / 3 = 66.7 -> 64; the last share takes the rest
  EXPECT_EQ(share_of(100, 0, 3).begin, 0);
  EXPECT_EQ(share_of(100, 0, 3).end, 32);
  EXPECT_EQ(share_of(100, 1, 3).begin, 32);
  EXPECT_EQ(share_of(100, 1, 3).end, 64);
  EXPECT_EQ(share_of(100, 2, 3).begin, 64);
  EXPECT_EQ(share_of(100, 2, 3).end, 100);
  // fewer than 8 per part: all to the last
  EXPECT_EQ(share_of(10, 2, 4).end, 0);
  EXPECT_EQ(share_of(10, 3, 4).begin, 0);
  EXPECT_EQ(share_of(10, 3, 4).end, 10);
  EXPECT_EQ(share_of(7, 0, 1).end, 7);
}

TEST(StageTeam, RunsTheThreadsAskedForEvenPastTheCores) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<int> seen(threads, 0);
    std::atomic<int> wrong_size{0};
    StageTeam::run(threads, [&](StageTeam& team) {
      wrong_size += team.size() != threads;
      ++seen[team.thread()];  // each thread its own slot
    });
    EXPECT_EQ(wrong_size, 0) << threads << " threads";
    for (int t = 0; t < threads; ++t) EXPECT_EQ(seen[t], 1) << "thread " << t << " of " << threads;
  }
}

TEST(StageTeam, SerialWorkRunsOnceAfterEveryThreadsShareAndAllSeeIt) {
  constexpr int threads = 4, rounds = 50, n = 1000;
  std::vector<int> data(n, 0);
  int serial_runs = 0;
  long sum_seen_wrong = 0;
  std::atomic<long> wrong{0};
  StageTeam::run(threads, [&](StageTeam& team) {
    const Range mine = team.share(n);
    for (int r = 1; r <= rounds; ++r) {
      for (int i = mine.begin; i < mine.end; ++i) ++data[i];
      team.serial([&] {
        ++serial_runs;
        for (int v : data) sum_seen_wrong += v != r;  // every share done before the serial work
      });
      wrong += serial_runs != r;  // its effect seen by every thread
      team.wait();                // nobody starts the next round while another still checks this one
    }
  });
  EXPECT_EQ(serial_runs, rounds);
  EXPECT_EQ(sum_seen_wrong, 0);
  EXPECT_EQ(wrong, 0);
}

TEST(StageTeam, EachStageIsBookedOnceWithItsSerialWork) {
  struct Profile {
    double slow = 0, quick = 0;
  } profile;
  StageTeam::run(3, [&](StageTeam& team) {
    team.end_stage(profile.slow, [] { std::this_thread::sleep_for(std::chrono::milliseconds(30)); });
    team.end_stage(profile.quick);
  });
  EXPECT_GE(profile.slow, 0.030);
  EXPECT_LT(profile.slow, 1.0);
  EXPECT_LT(profile.quick, profile.slow);
}

}  // namespace
}  // namespace clothsim
