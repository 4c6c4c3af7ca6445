#pragma once
// A gtest check of a Vec3 against the expected one, shared by the collider tests.
#include <gtest/gtest.h>

#include "clothsim/vec3.h"

namespace clothsim::test {

inline void expect_near(const Vec3& got, const Vec3& want, double tol = 1e-12) {
  EXPECT_NEAR((got - want).norm(), 0.0, tol) << "got " << got.transpose() << " want " << want.transpose();
}

}  // namespace clothsim::test
