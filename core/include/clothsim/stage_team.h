#pragma once
// The scheduler both solvers share: a team of threads that runs a step's stages.
//
// A solver's step is a list of stages, one line each, in the order they run.
// A stage is a kernel over a range (of masses, triangles, hash buckets or
// chains of springs) and a context (the step's inputs and scratch memory);
// kernels know nothing of threads. How a stage is shared lives beside the
// stage: which range each thread takes (StageTeam::share), where the threads
// must meet (wait, a barrier wherever a stage reads what another thread
// wrote), and what runs on one thread between two barriers (serial, on the
// last thread to arrive, while the others wait).
//
// run_team() starts the threads once per call (one OpenMP parallel region)
// and every thread runs the same body, so a call of k steps pays for starting
// the threads once. The barrier spins (spin_barrier.h).
//
// Each stage's time is booked into the solver's profile, a struct with one
// `double` of seconds per stage it names: end_stage(profile.forces) books
// the time since the last booking, once, on the last thread to arrive.
#include <chrono>
#include <type_traits>
#include <utility>

#include "clothsim/spin_barrier.h"

namespace clothsim {

// [begin, end) of masses, triangles, buckets, ...
struct Range {
  int begin, end;
};

// Part `part` of `parts` of [0, n): cut at multiples of 8 (one cache line of
// doubles), the last part reaching n.
Range share_of(int n, int part, int parts);

// The threads the machine runs at once (OpenMP's count or the processors, at
// least 2): what scratch memory built per thread is sized for.
int machine_thread_count();

// OpenMP's default team size (OMP_NUM_THREADS, else the cores).
int default_thread_count();

class StageTeam {
 public:
  using Clock = std::chrono::steady_clock;

  int thread() const { return thread_; }  // 0 .. size() - 1
  int size() const { return size_; }
  // This thread's share of [0, n).
  Range share(int n) const { return share_of(n, thread_, size_); }

  // A barrier: returns once every thread of the team has called it.
  void wait() {
    if (size_ > 1) shared_->barrier.wait();
  }
  // A barrier whose last thread to arrive runs work() before any leaves, so
  // every thread sees its effects.
  template <class Work>
  void serial(Work&& work) {
    if (size_ == 1)
      work();
    else
      shared_->barrier.wait(std::forward<Work>(work));
  }
  // Adds the seconds since the last booking to `seconds`. On one thread at a
  // time: inside serial(), or in a team of one.
  void book(double& seconds) {
    const Clock::time_point now = Clock::now();
    seconds += std::chrono::duration<double>(now - shared_->mark).count();
    shared_->mark = now;
  }
  // Ends a stage: serial(work), then its time (work's included) booked to `seconds`.
  template <class Work>
  void end_stage(double& seconds, Work&& work) {
    serial([&] {
      work();
      book(seconds);
    });
  }
  void end_stage(double& seconds) {
    end_stage(seconds, [] {});
  }

  // Runs body(team) on `threads` threads at once (OpenMP may give fewer:
  // size() says how many), each with its own StageTeam.
  template <class Body>
  static void run(int threads, Body&& body) {
    auto call = [](StageTeam& team, void* b) { (*static_cast<std::remove_reference_t<Body>*>(b))(team); };
    run_region(threads, call, &body);
  }

 private:
  struct Shared {
    SpinBarrier barrier;
    Clock::time_point mark;  // the last booking
  };
  StageTeam(Shared* shared, int thread, int size) : shared_(shared), thread_(thread), size_(size) {}
  // The parallel region itself (stage_team.cpp): the header needs no OpenMP.
  static void run_region(int threads, void (*body)(StageTeam&, void*), void* context);

  Shared* shared_;
  int thread_, size_;
};

}  // namespace clothsim
