#include "clothsim/spin_barrier.h"

#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace clothsim {
namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// Pauses before a waiter starts yielding (tens of microseconds): far longer than a
// step's stages take to even out, far shorter than a scheduler time slice.
constexpr int spins_before_yield = 2000;

}  // namespace

void SpinBarrier::reset(int threads) {
  threads_ = threads;
  arrived_.store(0, std::memory_order_relaxed);
}

void SpinBarrier::wait_for_change(unsigned generation) const {
  for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
    if (spins < spins_before_yield)
      cpu_relax();
    else
      std::this_thread::yield();
  }
}

}  // namespace clothsim
