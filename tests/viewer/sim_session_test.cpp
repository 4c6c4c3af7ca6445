// The viewer's simulation session without a window: loading, keeping the
// current scene on a failed load, restart, frame stepping and stats.
#include "clothsim_viewer/sim_session.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "clothsim/errors.h"

using namespace clothsim;

namespace {
std::filesystem::path scene(const char* name) {
  const char* dir = std::getenv("CLOTHSIM_SCENE_DIR");
  return std::filesystem::path(dir ? dir : "scene") / name;
}
std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(SimSession, LoadsAScene) {
  SimSession s(scene("sphere.json"), std::nullopt, 1);
  EXPECT_EQ(s.model().particle_count, 2500);
  EXPECT_EQ(s.colliders().spheres.size(), 1u);
  EXPECT_TRUE(s.scene_changed);
  EXPECT_EQ(s.simulated_frames(), 0);
}

TEST(SimSession, BadSceneAtStartThrows) {
  EXPECT_THROW(SimSession(scene("does-not-exist.json"), std::nullopt, 1), Error);
}

TEST(SimSession, AdvanceFrameRunsStepsPerFrame) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  s.params().simulation_steps = 7;
  EXPECT_TRUE(s.advance_frame());
  EXPECT_EQ(s.state().step_count, 7u);
  EXPECT_EQ(s.simulated_frames(), 1);
}

TEST(SimSession, RestartRestoresTheStartPositionsAndKeepsParams) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  const ClothState start = s.state();
  s.params().ks = 1234;
  for (int i = 0; i < 3; ++i) s.advance_frame();
  EXPECT_NE(state_hash(s.state()), state_hash(start));
  s.restart();
  EXPECT_EQ(s.state(), start);
  EXPECT_EQ(s.simulated_frames(), 0);
  EXPECT_EQ(s.params().ks, 1234);
}

TEST(SimSession, FailedLoadKeepsTheCurrentScene) {
  SimSession s(scene("sphere.json"), std::nullopt, 1);
  s.advance_frame();
  s.scene_changed = false;
  const ClothState before = s.state();
  const auto bad = write_temp("clothsim_viewer_bad_scene.json", "{ \"cloth\": { \"width\": -1 } }");
  const std::string error = s.try_load(bad);
  EXPECT_FALSE(error.empty());
  EXPECT_NE(error.find("clothsim_viewer_bad_scene.json"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_FALSE(s.scene_changed);
  EXPECT_EQ(s.state(), before);
  EXPECT_EQ(s.scene_path(), scene("sphere.json"));
  EXPECT_EQ(s.colliders().spheres.size(), 1u);
  const std::string missing = s.try_load(scene("no-such-scene.json"));
  EXPECT_FALSE(missing.empty());
  EXPECT_EQ(s.state(), before);
}

TEST(SimSession, SuccessfulLoadReplacesTheScene) {
  SimSession s(scene("sphere.json"), std::nullopt, 1);
  s.scene_changed = false;
  EXPECT_EQ(s.try_load(scene("plane.json")), "");
  EXPECT_TRUE(s.scene_changed);
  EXPECT_TRUE(s.colliders().spheres.empty());
  EXPECT_EQ(s.colliders().planes.size(), 1u);
  EXPECT_EQ(s.state().step_count, 0u);
}

TEST(SimSession, StabilityFollowsTheEditedParameters) {
  SimSession s(scene("sphere.json"), std::nullopt, 1);
  const double seed_load = s.stability().load();
  EXPECT_NEAR(seed_load, estimate_stability(s.model(), s.params()).load(), 0.0);
  EXPECT_TRUE(s.stability().stable());
  s.params().ks *= 100.0;  // omega grows by 10: past the limit
  EXPECT_NEAR(s.stability().load(), 10.0 * seed_load, 1e-12);
  EXPECT_FALSE(s.stability().stable());
  s.params().simulation_steps *= 20;  // dt / 20: half the seed's load
  EXPECT_NEAR(s.stability().load(), 0.5 * seed_load, 1e-12);
  // a new grid is worked out afresh even with the same parameters: 10 x 10
  // masses weigh 25 times the 50 x 50 ones, omega is a fifth
  const SimParams kept = s.params();
  const auto coarse = write_temp("clothsim_viewer_coarse.json",
                                 R"({"cloth": {"width": 1, "height": 1, "num_width_points": 10, "num_height_points": 10}})");
  ASSERT_EQ(s.try_load(coarse), "");
  s.params() = kept;
  EXPECT_NEAR(s.stability().load(), 0.5 * seed_load / 5.0, 1e-12);
}

TEST(SimSession, SeedOverridesTheScene) {
  SimSession a(scene("selfCollision.json"), 1, 1), b(scene("selfCollision.json"), 2, 1);
  EXPECT_NE(state_hash(a.state()), state_hash(b.state()));
}

TEST(SimSession, StatsCoverAWindowOfFrames) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  for (int i = 0; i < 6; ++i) {
    s.advance_frame();
    s.count_displayed_frame(0.1);  // 10 displayed frames per second
  }
  const FrameStats& st = s.stats();
  EXPECT_NEAR(st.fps, 10.0, 1e-9);
  EXPECT_GT(st.sim_ms_per_frame, 0);
  // 1/90 s simulated per 0.1 s of wall time
  EXPECT_NEAR(st.realtime_factor, (1.0 / 90) / 0.1, 1e-9);
  EXPECT_GT(st.stage_ms_per_frame.forces, 0);
  EXPECT_GE(st.stage_ms_per_frame.total(), 0.0);
}

// --- the history (state_history.h) ----------------------------------------------------

namespace {
// `frames` frames from the scene's start, on one thread.
ClothState run_straight(const char* name, int frames) {
  SimSession s(scene(name), std::nullopt, 1);
  for (int i = 0; i < frames; ++i) EXPECT_TRUE(s.advance_frame());
  return s.state();
}
}  // namespace

TEST(SimSession, ScrubbingBackAndResumingGivesTheBitsOfARunThatNeverWentFurther) {
  // selfCollision: the step's hints (hash buckets, contacts last step) are in play
  SimSession s(scene("selfCollision.json"), std::nullopt, 1);
  ClothState at_25;
  for (int i = 1; i <= 40; ++i) {
    ASSERT_TRUE(s.advance_frame());
    if (i == 25) at_25 = s.state();
  }
  ASSERT_TRUE(s.seek(25));
  EXPECT_EQ(s.simulated_frames(), 25);
  EXPECT_EQ(s.state(), at_25);
  EXPECT_EQ(s.history().last_frame(), 40) << "the later frames stay until the simulation resumes";
  ASSERT_TRUE(s.advance_frame());
  EXPECT_EQ(s.history().last_frame(), 26) << "resuming drops the later frames";
  for (int i = 27; i <= 35; ++i) ASSERT_TRUE(s.advance_frame());
  // every field: positions, last positions, masks, time, step count
  EXPECT_EQ(s.state(), run_straight("selfCollision.json", 35));
}

TEST(SimSession, ScrubbingBackBeforeATearBringsTheSpringsBack) {
  SimSession s(scene("tear.json"), std::nullopt, 1);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(s.advance_frame());
  const int torn_at_50 = s.state().torn_springs;
  ASSERT_TRUE(s.seek(30));
  const int torn_at_30 = s.state().torn_springs;
  EXPECT_LT(torn_at_30, torn_at_50) << "the scene should tear between frames 30 and 50";
  for (int i = 30; i < 45; ++i) ASSERT_TRUE(s.advance_frame());
  EXPECT_EQ(s.state(), run_straight("tear.json", 45));
}

TEST(SimSession, ScrubbingBackUndoesLaterPinsAndDrags) {
  SimSession s(scene("sphere.json"), std::nullopt, 1);
  const ColliderRef sphere{ColliderKind::sphere, 0};
  const Vec3 centre = s.collider_centre(sphere);
  const int vertex = s.model().index(10, 10);
  for (int i = 0; i < 3; ++i) s.advance_frame();
  s.set_pinned(vertex, true);
  s.move_collider(sphere, Vec3(0.2, 0, 0), true);
  s.grab(s.model().index(30, 30), Vec3(0, 1, 0));
  for (int i = 0; i < 3; ++i) s.advance_frame();
  ASSERT_TRUE(s.seek(2));
  EXPECT_EQ(s.model().pinned[vertex], 0);
  EXPECT_EQ(s.model().pinned[s.model().index(30, 30)], 0) << "the held mass is let go, not left pinned";
  EXPECT_FALSE(s.grabbed());
  EXPECT_EQ(s.collider_centre(sphere), centre);
  // and forward again to where the pin and the drag were made: they are back
  ASSERT_TRUE(s.seek(5));
  EXPECT_EQ(s.model().pinned[vertex], 1);
  EXPECT_NEAR((s.collider_centre(sphere) - centre - Vec3(0.2, 0, 0)).norm(), 0, 1e-12);
}

TEST(SimSession, TheHistoryKeepsTheLastTenSimulatedSeconds) {
  // 10 frames/s: the ring holds 10 s = 100 frames and the current one
  const auto path =
      write_temp("clothsim_viewer_history.json",
                 R"({"cloth": {"width": 1, "height": 1, "num_width_points": 6, "num_height_points": 6},
                                   "frames_per_sec": 10, "simulation_steps": 40})");
  SimSession s(path, std::nullopt, 1);
  EXPECT_EQ(s.history_capacity(), 101u);
  EXPECT_EQ(s.history().size(), 1u);  // frame 0
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(s.advance_frame());
  EXPECT_EQ(s.history().size(), 101u);
  EXPECT_EQ(s.history().first_frame(), 50);
  EXPECT_EQ(s.history().last_frame(), 150);
  const ClothState now = s.state();
  EXPECT_FALSE(s.seek(49));
  EXPECT_EQ(s.state(), now) << "a frame no longer kept changes nothing";
  EXPECT_TRUE(s.seek(50));
  EXPECT_NEAR(s.state().time, 5.0, 1e-9);
  s.restart();
  EXPECT_EQ(s.history().size(), 1u);
  EXPECT_EQ(s.history().first_frame(), 0);
}
