#include "clothsim/wind.h"

#include <cmath>

namespace clothsim {
namespace {

// Three waves per axis: wave vector (cycles per length_scale), frequency
// (cycles per time_scale), phase (cycles). Wave vectors point different ways
// and have incommensurate lengths (about 0.5, 0.8 and 1.3), so the field does
// not repeat along any short line.
struct Wave {
  double kx, ky, kz, omega, phase;
};
constexpr double amplitude[3] = {0.5, 0.3, 0.2};
constexpr Wave waves[3][3] = {
    {{0.31, 0.27, -0.29, 0.47, 0.13}, {-0.52, 0.41, 0.43, 0.83, 0.61}, {0.64, -0.87, 0.72, 1.31, 0.29}},
    {{-0.23, 0.35, 0.28, 0.53, 0.77}, {0.45, 0.56, -0.38, 0.79, 0.05}, {-0.91, 0.58, 0.77, 1.27, 0.41}},
    {{0.37, -0.21, 0.26, 0.43, 0.91}, {0.33, 0.47, 0.58, 0.89, 0.37}, {0.71, 0.83, -0.79, 1.37, 0.67}},
};

}  // namespace

double wind_wave(double s) {
  // u in [-1, 1): -4 u (1 - |u|) is one arc up on [-1, 0) and one down on
  // [0, 1), slope -4 at u = 0 and +4 at u = +-1 on both sides: C^1 and periodic
  const double u = 2.0 * (s - std::floor(s)) - 1.0;
  return -4.0 * u * (1.0 - std::abs(u));
}

Vec3 wind_velocity(const Wind& wind, const Vec3& point, double time) {
  const Vec3 mean = wind.speed * wind.direction;
  if (wind.turbulence == 0.0) return mean;
  const Vec3 xi = (point - mean * time) / wind.length_scale;
  const double tau = time / wind.time_scale;
  Vec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Wave& w = waves[axis][i];
      sum +=
          amplitude[i] * wind_wave(w.kx * xi.x() + w.ky * xi.y() + w.kz * xi.z() + w.omega * tau + w.phase);
    }
    g[axis] = sum;
  }
  return mean + (wind.turbulence * wind.speed) * g;
}

Vec3 triangle_aerodynamic_force(const Wind& wind, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                const Vec3& relative_velocity) {
  // N = (p1 - p0) x (p2 - p0) = 2 A n, so with vN = v.N:
  //   F_d = 1/2 rho C_d (|N|/2) (|vN|/|N|) v             = rho C_d |vN| v / 4
  //   F_l = 1/2 rho C_l (vN/2) / (|v| |N|) (vN v - |v|^2 N) = rho C_l vN (vN v - |v|^2 N) / (4 |v| |N|)
  const Vec3 N = (p1 - p0).cross(p2 - p0);
  const Vec3& v = relative_velocity;
  const double v2 = v.squaredNorm();
  const double N2 = N.squaredNorm();
  if (v2 == 0.0 || N2 == 0.0) return Vec3::Zero();
  const double vN = v.dot(N);
  const double drag = wind.air_density * wind.drag_coefficient * std::abs(vN) / 4.0;
  const double lift = wind.air_density * wind.lift_coefficient * vN / (4.0 * std::sqrt(v2 * N2));
  return drag * v + lift * (vN * v - v2 * N);
}

}  // namespace clothsim
