#pragma once
// A barrier for the stepper's threads that spins instead of sleeping.
// libgomp's `omp barrier` makes a futex system call on every barrier, costly
// next to a 50x50 step of tens of microseconds with up to six barriers;
// spinning costs a fraction of that (docs/performance.md). A waiter yields
// its core after a short spin, so an oversubscribed machine (more threads
// than free cores) still makes progress.
#include <atomic>

namespace clothsim {

class SpinBarrier {
 public:
  // Sets the number of threads that meet at the barrier; call while nobody waits.
  void reset(int threads);
  // Returns once all threads have called wait(). The last thread to arrive
  // runs `last_arrival()` before letting the others go, so its effects are
  // seen by every thread after the barrier (a `master` section between two
  // barriers, in one barrier).
  template <class Work>
  void wait(Work&& last_arrival) {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
      last_arrival();
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    wait_for_change(generation);
  }
  void wait() {
    wait([] {});
  }

 private:
  void wait_for_change(unsigned generation) const;

  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};  // own cache line: waiters read it
  int threads_ = 1;
};

}  // namespace clothsim
