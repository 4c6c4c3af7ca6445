// SpinBarrier: nobody leaves before everyone has arrived, the last arrival's
// work runs once per round and is seen by all, and it can be reused.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "clothsim/spin_barrier.h"

namespace clothsim {
namespace {

// Each round, every thread adds one to its own slot, meets the others, and
// checks that all slots (and the count the last arrival kept) are at the round.
int rounds_that_disagree(int threads, int rounds) {
  SpinBarrier barrier;
  barrier.reset(threads);
  std::vector<int> slot(threads, 0);
  int completed = 0;  // written only by last arrivals
  std::atomic<int> disagreements{0};
  auto work = [&](int t) {
    for (int r = 1; r <= rounds; ++r) {
      ++slot[t];
      barrier.wait([&] { ++completed; });
      for (int u = 0; u < threads; ++u) disagreements += slot[u] < r;
      disagreements += completed != r;
      barrier.wait();  // nobody starts the next round while another still checks this one
    }
  };
  std::vector<std::thread> team;
  for (int t = 1; t < threads; ++t) team.emplace_back(work, t);
  work(0);
  for (auto& th : team) th.join();
  return disagreements + (completed != rounds);
}

TEST(SpinBarrier, EveryoneSeesEveryoneElsesWorkEachRound) {
  EXPECT_EQ(rounds_that_disagree(2, 5000), 0);
  EXPECT_EQ(rounds_that_disagree(4, 200), 0);  // more threads than this machine's cores: the yield path
}

TEST(SpinBarrier, OneThreadRunsTheLastArrivalWorkAtOnce) {
  SpinBarrier barrier;
  barrier.reset(1);
  int runs = 0;
  for (int r = 0; r < 3; ++r) barrier.wait([&] { ++runs; });
  EXPECT_EQ(runs, 3);
}

}  // namespace
}  // namespace clothsim
