#pragma once
// Wind: the air velocity field and the aerodynamic force it puts on one
// triangle of the cloth. Pure functions on values; the step calls them per
// triangle (docs/wind.md).
#include "clothsim/sim_params.h"
#include "clothsim/vec3.h"

namespace clothsim {

// Air velocity (m/s) at `point` (m) and `time` (s): the mean flow
// speed * direction plus, when turbulence > 0, turbulence * speed * g, where
// each component of g is a sum of three smooth periodic waves (amplitudes
// 0.5, 0.3, 0.2, so |g_k| <= 1) in the gust coordinates
//   xi = (point - speed * direction * time) / length_scale,  tau = time / time_scale.
// Gusts are carried downwind by the mean flow (Taylor's frozen turbulence)
// and change shape over time_scale. Deterministic: the same arguments give
// the same bits on any machine (only +, *, floor; no libm transcendental).
Vec3 wind_velocity(const Wind& wind, const Vec3& point, double time);

// The periodic wave under the turbulence: period 1, values in [-1, 1], C^1;
// two parabolic arcs that stay within 0.06 of sin(2 pi s).
double wind_wave(double s);

// Aerodynamic force (N) on the triangle p0 p1 p2 (m) when the air moves at
// `relative_velocity` v = v_air - v_triangle (m/s) with respect to it.
// Two-sided flat-plate lift/drag, after Bullet Physics' soft-body model
// V_TwoSidedLiftDrag (btSoftBody.cpp, addAeroForceToNode), with area A and
// unit normal n from the cross product:
//   drag  F_d = 1/2 rho C_d A |v.n| v                       (along the flow,
//               = 1/2 rho C_d |v|^2 times the area A |cos| the flow sees)
//   lift  F_l = 1/2 rho C_l A (v.n)/|v| ((v.n) v - |v|^2 n)  (across the flow,
//               in the plane of v and n; magnitude 1/2 rho C_l A |v|^2 |cos sin|)
// Bullet's lift grows as |v|; here it grows as |v|^2 like the drag, so C_l is
// dimensionless. Both are unchanged when n flips (two-sided), and zero when
// the flow runs in the plane of the triangle or the triangle is degenerate.
Vec3 triangle_aerodynamic_force(const Wind& wind, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                const Vec3& relative_velocity);

}  // namespace clothsim
