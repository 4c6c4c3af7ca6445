// clothsim-machine-probe: the machine's own rates, the yardstick of
// docs/performance.md ("Where the limit is"): double-precision vector
// arithmetic, square root and division, streaming reads from each level of
// the memory hierarchy, and what it costs one core to read what the other
// core has just written (the step hands the cloth between its threads).
// Each figure is the best of several runs: what the machine can do when
// nothing else on this shared host gets in the way.
#include <CLI/CLI.hpp>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

namespace {

// Eight doubles: one AVX-512 register, the width of the step's kernels.
using Lanes = double __attribute__((vector_size(8 * sizeof(double))));
constexpr int lanes = 8;

template <class F>
double best_seconds(int repeats, F&& f) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

volatile double sink;  // results go here, so no loop is optimised away

// Eight independent chains of x = x m + c, each a multiply and an add (no
// contraction: the project builds with -ffp-contract=off): 8 x 8 x 2 flops a round.
double vector_flops_per_second(long rounds) {
  const Lanes m = Lanes{} + 0.999999, c = Lanes{} + 1e-6;
  Lanes x[8];
  for (int k = 0; k < 8; ++k) x[k] = Lanes{} + 1.0 + k;
  const double s = best_seconds(5, [&] {
    Lanes a = x[0], b = x[1], d = x[2], e = x[3], f = x[4], g = x[5], h = x[6], i = x[7];
    for (long r = 0; r < rounds; ++r) {
      a = a * m + c, b = b * m + c, d = d * m + c, e = e * m + c;
      f = f * m + c, g = g * m + c, h = h * m + c, i = i * m + c;
    }
    const Lanes all = a + b + d + e + f + g + h + i;
    sink = all[0];
  });
  return rounds * 8.0 * lanes * 2.0 / s;
}

// Square roots or divisions (or both: they share one unit on some cores)
// over 64 independent values in L1, a vectorised loop.
enum class Divider { sqrt, divide, both };
double divider_ns_per_value(Divider op, long rounds) {
  constexpr int n = 64;
  alignas(64) double a[n], b[n];
  for (int k = 0; k < n; ++k) a[k] = b[k] = 1.5 + k * 1e-3;
  const double c = 1.0000001;
  const double s = best_seconds(5, [&] {
    for (long r = 0; r < rounds; ++r) {
      if (op != Divider::divide)
        for (int k = 0; k < n; ++k) a[k] = std::sqrt(a[k]);
      if (op != Divider::sqrt)
        for (int k = 0; k < n; ++k) b[k] = c / b[k];
    }
    double all = 0.0;  // every value, or the compiler computes only the ones read
    for (int k = 0; k < n; ++k) all += a[k] + b[k];
    sink = all;
  });
  return 1e9 * s / (rounds * double(n));
}

// Sum of a buffer of `bytes`, read `passes` times with four vector accumulators.
double read_bytes_per_second(std::size_t bytes, int passes) {
  std::vector<double> buf(bytes / sizeof(double), 1.0);
  const std::size_t vectors = buf.size() / lanes;
  const double s = best_seconds(5, [&] {
    Lanes acc[4] = {};
    for (int p = 0; p < passes; ++p)
      for (std::size_t v = 0; v + 4 <= vectors; v += 4)
        for (int k = 0; k < 4; ++k) {
          Lanes x;
          std::memcpy(&x, buf.data() + (v + k) * lanes, sizeof x);
          acc[k] += x;
        }
    const Lanes all = acc[0] + acc[1] + acc[2] + acc[3];
    sink = all[0];
  });
  return double(bytes) * passes / s;
}

bool pin_to_cpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// Round trips of one cache line between a thread on cpu 0 and one on cpu 1.
double round_trip_ns(long trips) {
  std::atomic<long> turn{0};
  std::thread other([&] {
    pin_to_cpu(1);
    for (long t = 0; t < trips; ++t) {
      while (turn.load(std::memory_order_acquire) != 2 * t + 1) {
      }
      turn.store(2 * t + 2, std::memory_order_release);
    }
  });
  pin_to_cpu(0);
  const auto start = std::chrono::steady_clock::now();
  for (long t = 0; t < trips; ++t) {
    turn.store(2 * t + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * t + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  other.join();
  return 1e9 * s / trips;
}

// ns per 64-byte line for cpu 0 to read `bytes` just written by `writer_cpu`
// (0: itself, its own cache; 1: the other core). Best of `repeats`.
double read_after_write_ns_per_line(std::size_t bytes, int writer_cpu, int repeats) {
  std::vector<double> buf(bytes / sizeof(double), 0.0);
  pin_to_cpu(0);
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    auto write = [&] {
      pin_to_cpu(writer_cpu);
      for (std::size_t i = 0; i < buf.size(); ++i) buf[i] = double(i + r);
    };
    if (writer_cpu == 0)
      write();
    else
      std::thread(write).join();
    pin_to_cpu(0);
    const auto start = std::chrono::steady_clock::now();
    Lanes acc = {};
    for (std::size_t v = 0; v + lanes <= buf.size(); v += lanes) {
      Lanes x;
      std::memcpy(&x, buf.data() + v, sizeof x);
      acc += x;
    }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    sink = acc[0];
  }
  return 1e9 * best / (double(bytes) / 64.0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("clothsim-machine-probe: this machine's arithmetic, divider, memory and core-to-core rates");
  CLI11_PARSE(app, argc, argv);
  pin_to_cpu(0);
  std::printf("double-precision vector multiply+add (8 lanes, no FMA): %.1f GFLOP/s on one core\n",
              vector_flops_per_second(20'000'000) / 1e9);
  std::printf("square root: %.3f ns per value; division: %.3f ns; one of each: %.3f ns (vectorised, one core)\n",
              divider_ns_per_value(Divider::sqrt, 200'000), divider_ns_per_value(Divider::divide, 200'000),
              divider_ns_per_value(Divider::both, 200'000));
  const struct {
    const char* level;
    std::size_t bytes;
    int passes;
  } sizes[] = {{"32 KiB (L1)", 32 << 10, 20000}, {"512 KiB (L2)", 512 << 10, 1000}, {"8 MiB (L3)", 8 << 20, 50},
               {"32 MiB", 32 << 20, 10}, {"256 MiB (memory)", std::size_t{256} << 20, 2}};
  for (const auto& s : sizes)
    std::printf("streaming read, %-17s %6.1f GB/s on one core\n", s.level, read_bytes_per_second(s.bytes, s.passes) / 1e9);
  if (std::thread::hardware_concurrency() < 2 || !pin_to_cpu(1)) {
    std::printf("one cpu: no core-to-core figures\n");
    return 0;
  }
  pin_to_cpu(0);
  std::printf("cache line round trip cpu 0 <-> cpu 1: %.0f ns\n", round_trip_ns(200'000));
  for (std::size_t bytes : {std::size_t{60} << 10, std::size_t{960} << 10})
    std::printf("cpu 0 reading %zu KiB: written by itself %.2f ns per line, by cpu 1 %.2f ns per line\n", bytes >> 10,
                read_after_write_ns_per_line(bytes, 0, 50), read_after_write_ns_per_line(bytes, 1, 50));
  return 0;
}
