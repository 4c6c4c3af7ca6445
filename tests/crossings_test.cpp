// The crossing counter on a hand-placed 2 x 2 cloth: triangle 0 = {p00, p01, p10},
// triangle 1 = {p10, p01, p11}, so p11 is not a corner of triangle 0, nor p00 of 1.
#include <gtest/gtest.h>

#include "clothsim/crossings.h"

namespace clothsim {
namespace {

struct Square {
  Square() {
    ClothSpec spec;
    spec.num_width_points = spec.num_height_points = 2;
    model = build_cloth_model(spec);
    state = model.initial_state();
    // triangle 0 flat in z = 0: p00 at the origin, p10 on x, p01 on y
    for (const auto& [i, p] : {std::pair{0, Vec3(0, 0, 0)}, {1, Vec3(1, 0, 0)}, {2, Vec3(0, 1, 0)}}) place(i, p, p);
  }
  void place(int i, const Vec3& last, const Vec3& now) {
    state.set(i, now);
    for (int axis = 0; axis < 3; ++axis) state.last_position[axis][i] = last[axis];
  }
  ClothModel model;
  ClothState state;
};

TEST(ProjectsInside, ClosedTriangleAnyHeight) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(projects_inside({0.2, 0.3, 5}, a, b, c));
  EXPECT_TRUE(projects_inside({0.5, 0.5, -1}, a, b, c));  // on the hypotenuse
  EXPECT_FALSE(projects_inside({0.6, 0.6, 0}, a, b, c));
  EXPECT_FALSE(projects_inside({-0.01, 0.5, 0}, a, b, c));
  EXPECT_FALSE(projects_inside({0.2, 0.2, 0}, a, b, b));  // degenerate
}

TEST(CountCrossings, FoldFlippingThroughCountsBothWays) {
  Square s;
  ASSERT_EQ(s.model.triangles[0], (std::array<int, 3>{0, 2, 1}));
  // p11 folded over triangle 0 goes through it from z = 0.5 to z = -0.5 ...
  s.place(3, {0.2, 0.2, 0.5}, {0.2, 0.2, -0.5});
  // ... and, seen from triangle 1 that it drags along, p00 goes through
  // triangle 1: the origin projects onto it at weights (0.15, 0.15, 0.70) both times
  EXPECT_EQ(count_crossings(s.model, s.state), 2);
}

TEST(CountCrossings, NoSideChangeOrOutsideIsNoCrossing) {
  Square s;
  s.place(3, {0.2, 0.2, 0.5}, {0.2, 0.2, 0.1});  // comes near, stays above
  EXPECT_EQ(count_crossings(s.model, s.state), 0);
  s.place(3, {0.8, 0.8, 0.5}, {0.8, 0.8, -0.5});  // through the plane beyond the hypotenuse
  EXPECT_EQ(count_crossings(s.model, s.state), 0);
  s.place(3, {0.2, 0.2, 0.5}, {0.2, 0.2, 0.5});  // still
  EXPECT_EQ(count_crossings(s.model, s.state), 0);
}

}  // namespace
}  // namespace clothsim
