#pragma once
// The step's per-spring and per-mass formulas, written once for a double and
// for a vector of them (Lanes): every kernel, scalar or vectorised, rounds the
// same way, so the fast paths match the reference bit for bit.
#include <cstddef>

#include "lanes.h"
#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN

template <class T>
struct Force3T {
  T x, y, z;
};

// Hooke for a spring whose far end is (dx, dy, dz) from this one:
// ks (|d| - rest) / |d| d, times alive (0 for a torn spring); 0 where the
// ends coincide.
template <class T>
[[gnu::always_inline]] inline Force3T<T> hooke(const T& dx, const T& dy, const T& dz, const T& rest, const T& alive,
                                               double ks) {
  const T len = square_root(dx * dx + dy * dy + dz * dz);
  const T stretch_force = alive * ks * (len - rest);
  const T s = where_positive(len, stretch_force / len);
  return {s * dx, s * dy, s * dz};
}

// Hooke for the spring at slot a of a family, b = a - off: the force on a
// (the force on b is its opposite).
[[gnu::always_inline]] inline Force3T<double> spring_force(const double* x, const double* y, const double* z,
                                                           std::ptrdiff_t a, std::ptrdiff_t off, const double* rest,
                                                           const float* alive, double ks) {
  return hooke(x[a - off] - x[a], y[a - off] - y[a], z[a - off] - z[a], rest[a], double(alive[a]), ks);
}

// Damped Verlet for one coordinate: x(t+dt) = x(t) + (1 - d/100) (x(t) -
// x(t-dt)) + F/m dt^2, with w = 0 for a pinned mass (it stays).
template <class T>
[[gnu::always_inline]] inline T verlet_position(const T& now, const T& before, const T& w, double keep, const T& force,
                                                double dt2_over_m) {
  return now + w * keep * (now - before) + w * force * dt2_over_m;
}

CLOTHSIM_SIMD_END
