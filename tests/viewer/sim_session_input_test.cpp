// The mouse's edits to the viewer's session: pins, a held vertex, a dragged collider.
#include <gtest/gtest.h>

#include <cstdlib>

#include "clothsim/cloth_metrics.h"
#include "clothsim_viewer/sim_session.h"

using namespace clothsim;

namespace {
std::filesystem::path scene(const char* name) {
  const char* dir = std::getenv("CLOTHSIM_SCENE_DIR");
  return std::filesystem::path(dir ? dir : "scene") / name;
}
const ColliderRef first_sphere{ColliderKind::sphere, 0};
}  // namespace

TEST(SimSessionInput, PinnedVertexStaysPutAndRestartBringsBackTheScenePins) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  const int i = s.model().index(25, 25);
  s.set_pinned(i, true);
  const Vec3 held = s.state().get(i);
  for (int f = 0; f < 20; ++f) s.advance_frame();
  EXPECT_EQ(s.state().get(i), held);
  s.set_pinned(i, false);
  for (int f = 0; f < 5; ++f) s.advance_frame();
  EXPECT_LT(s.state().get(i).y(), held.y() - 1e-3);
  // the scene's own pin at a corner, freed, comes back on restart
  const int corner = s.model().index(0, 0);
  ASSERT_EQ(s.model().pinned[corner], 1);
  s.set_pinned(corner, false);
  s.set_pinned(i, true);
  s.restart();
  EXPECT_EQ(s.model().pinned[corner], 1);
  EXPECT_EQ(s.model().pinned[i], 0);
  EXPECT_EQ(s.model().free_weight[i], 1.0);
}

TEST(SimSessionInput, GrabbedVertexReachesTheTargetAndIsLetGo) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  const int i = s.model().index(30, 40);
  const Vec3 target = s.state().get(i) + Vec3(0.1, 0.3, -0.05);
  s.grab(i, target);
  ASSERT_EQ(s.grabbed(), std::optional<int>(i));
  s.advance_frame();
  EXPECT_EQ(s.state().get(i), target);  // the last step of the frame puts it there
  const Vec3 next = target + Vec3(0, 0.05, 0);
  s.set_grab_target(next);
  s.advance_frame();
  EXPECT_EQ(s.state().get(i), next);
  s.release();
  EXPECT_EQ(s.grabbed(), std::nullopt);
  EXPECT_EQ(s.model().pinned[i], 0);  // back to its own (free) state
  for (int f = 0; f < 5; ++f) s.advance_frame();
  EXPECT_NE(s.state().get(i), next);
}

TEST(SimSessionInput, ReleasedVertexLeavesAtTheSpeedItWasPulled) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  s.params().gravity = Vec3::Zero();  // only the pull and the springs move it
  const int i = s.model().index(25, 25);
  const Vec3 start = s.state().get(i);
  s.grab(i, start + Vec3(0, 0.03, 0));  // 3 cm up over one frame of 30 steps
  s.advance_frame();
  s.release();
  const int steps = s.params().simulation_steps;
  // its Verlet velocity is the pull's: 1 mm per step
  EXPECT_NEAR((s.state().get(i) - s.state().get_last(i) - Vec3(0, 0.03 / steps, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((s.state().get(i) - (start + Vec3(0, 0.03, 0))).norm(), 0, 1e-15);  // released where it was held
}

TEST(SimSessionInput, GrabbingAPinnedVertexKeepsItPinnedAfterRelease) {
  SimSession s(scene("pinned2.json"), std::nullopt, 1);
  const int corner = s.model().index(0, 0);
  const Vec3 target = s.state().get(corner) + Vec3(-0.2, 0, 0);
  s.grab(corner, target);
  s.advance_frame();
  s.release();
  EXPECT_EQ(s.model().pinned[corner], 1);
  for (int f = 0; f < 5; ++f) s.advance_frame();
  EXPECT_EQ(s.state().get(corner), target);  // pinned where it was let go
}

TEST(SimSessionInput, DraggedColliderMovesOverTheFrameAndCarriesTheCloth) {
  SimSession s(scene("sphere.json"), std::nullopt, 1);
  for (int f = 0; f < 90; ++f) s.advance_frame();  // draped on the sphere
  const Vec3 start = s.collider_centre(first_sphere);
  EXPECT_EQ(start, Vec3(0.5, 0.2, 0.5));
  const double x0 = centroid(s.state()).x();
  // two moves before one frame add up, and the sphere gets there over that frame
  s.move_collider(first_sphere, {0.002, 0, 0}, false);
  s.move_collider(first_sphere, {0.001, 0, 0}, false);
  EXPECT_EQ(s.collider_centre(first_sphere), start);
  s.advance_frame();
  EXPECT_NEAR((s.collider_centre(first_sphere) - (start + Vec3(0.003, 0, 0))).norm(), 0, 1e-15);
  // 0.003 m a frame for 60 frames: 0.18 m at 0.27 m/s; friction 0.3 drags the draped cloth along
  for (int f = 0; f < 59; ++f) {
    s.move_collider(first_sphere, {0.003, 0, 0}, false);
    s.advance_frame();
  }
  EXPECT_NEAR(s.collider_centre(first_sphere).x(), 0.68, 1e-12);
  const double carried = centroid(s.state()).x() - x0;
  EXPECT_GT(carried, 0.05);
  // paused: at once
  s.move_collider(first_sphere, {0, 0, 0.1}, true);
  EXPECT_NEAR(s.collider_centre(first_sphere).z(), 0.6, 1e-12);
  s.restart();
  EXPECT_EQ(s.collider_centre(first_sphere), start);
}
