// Soak (label `soak`, excluded from the default ctest run): the shipped
// selfCollision and sphere scenes run headless for 10 simulated minutes each.
// Nothing goes non-finite or unstable, the kinetic energy stays bounded and
// does not creep up, and resident memory is flat from the first minute to the last.
//   CLOTHSIM_SOAK_SECONDS  simulated seconds per scene (default 600)
//   CLOTHSIM_SOAK_THREADS  stepper threads (default 1: run the two tests with ctest -j2)
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "clothsim/cloth_metrics.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace {

double env_number(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

// Resident set size in bytes, from /proc/self/statm (second field, in pages).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double size_pages = 0, resident_pages = 0;
  statm >> size_pages >> resident_pages;
  return resident_pages * static_cast<double>(sysconf(_SC_PAGESIZE));
}

void soak(const std::string& scene_name) {
  const double seconds = env_number("CLOTHSIM_SOAK_SECONDS", 600);
  clothsim::test::Run run(clothsim::test::shipped_scene(scene_name));
  run.options.threads = static_cast<int>(env_number("CLOTHSIM_SOAK_THREADS", 1));
  const clothsim::SimParams& params = run.scene.params;
  const int fps = params.frames_per_sec;
  const long total_frames = std::lround(seconds * fps);
  const long minute_frames = std::min<long>(60L * fps, total_frames / 2);

  // Energy bound: the cloth can gain no more kinetic energy than the potential
  // energy of falling its own size plus the height it starts at, times two for margin.
  const double mass = run.model.point_mass(params) * run.model.particle_count;  // kg
  double top = 0;
  for (const auto& p : run.model.rest_position) top = std::max(top, p.y());
  const double drop = top + std::max(run.model.width, run.model.height);  // m
  const double energy_bound = 2.0 * mass * params.gravity.norm() * drop;  // J

  // Energy balance: damping, friction and Provot only take energy out, so the
  // kinetic energy never exceeds the potential energy released by the fall of
  // the centroid (5% and 1 J of slack for self-collision's small repulsion).
  // sphere.json has no floor: after some minutes the cloth slides off the
  // sphere and falls at its terminal speed (damping keeps 0.998 of the
  // velocity per step: v = g dt / 0.002 = 1.8 m/s, about 245 J), which this
  // allows and a "no livelier than the first minute" rule would not.
  const double start_height = clothsim::centroid(run.state).y();
  double first_minute_energy = 0, last_minute_energy = 0, max_energy = 0;
  double rss_after_first_minute = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long frame = 1; frame <= total_frames; ++frame) {
    run.frames(1);
    const clothsim::Instability inst = clothsim::check_stability(run.model, run.state);
    ASSERT_FALSE(inst.unstable) << scene_name << " at frame " << frame << ", step " << inst.step << ": "
                                << inst.reason;
    ASSERT_TRUE(clothsim::all_finite(run.state)) << scene_name << " at frame " << frame;
    const double energy = clothsim::kinetic_energy(run.model, params, run.state);
    ASSERT_TRUE(std::isfinite(energy)) << scene_name << " at frame " << frame;
    ASSERT_LE(energy, energy_bound) << scene_name << " at frame " << frame;
    const double released = mass * params.gravity.norm() * (start_height - clothsim::centroid(run.state).y());
    ASSERT_LE(energy, 1.05 * std::max(0.0, released) + 1.0) << scene_name << " at frame " << frame;
    max_energy = std::max(max_energy, energy);
    if (frame <= minute_frames) first_minute_energy = std::max(first_minute_energy, energy);
    if (frame > total_frames - minute_frames) last_minute_energy = std::max(last_minute_energy, energy);
    if (frame == minute_frames) rss_after_first_minute = resident_bytes();
  }
  const double rss_end = resident_bytes();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak %s: %.0f simulated s (%ld frames, %llu steps) in %.1f s wall, realtime x%.2f, threads %d\n",
              scene_name.c_str(), seconds, total_frames, static_cast<unsigned long long>(run.state.step_count), wall,
              seconds / wall, run.options.threads);
  std::printf("soak %s: kinetic energy max %.3g J (bound %.3g J), first minute %.3g J, last minute %.3g J\n",
              scene_name.c_str(), max_energy, energy_bound, first_minute_energy, last_minute_energy);
  std::printf("soak %s: resident memory %.2f MiB after the first minute, %.2f MiB at the end\n",
              scene_name.c_str(), rss_after_first_minute / 1048576.0, rss_end / 1048576.0);

  // step() allocates nothing: memory is flat (a few pages of slack for the C library)
  EXPECT_LE(rss_end - rss_after_first_minute, 256.0 * 1024) << scene_name;
}

TEST(Soak, SelfCollisionTenSimulatedMinutes) { soak("selfCollision.json"); }
TEST(Soak, SphereTenSimulatedMinutes) { soak("sphere.json"); }

}  // namespace
