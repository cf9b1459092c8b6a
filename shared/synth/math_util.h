#pragma once
// Small double-precision helpers shared by the synthesizer stages (Holden-style springs, easing).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mmrl::synth {

using V3 = Eigen::Vector3d;
using Q = Eigen::Quaterniond;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

inline double clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }
inline double lerp(double a, double b, double t) { return a + (b - a) * t; }
inline double smoothstep(double x) { x = clamp01(x); return x * x * (3.0 - 2.0 * x); }
inline double smoothstep(double e0, double e1, double x) { return smoothstep((x - e0) / (e1 - e0)); }
// Minimum-jerk easing: zero velocity and acceleration at both ends.
inline double min_jerk(double x) { x = clamp01(x); return x * x * x * (10.0 + x * (-15.0 + 6.0 * x)); }

inline Q rot_x(double a) { return Q(Eigen::AngleAxisd(a, V3::UnitX())); }
inline Q rot_y(double a) { return Q(Eigen::AngleAxisd(a, V3::UnitY())); }
inline Q rot_z(double a) { return Q(Eigen::AngleAxisd(a, V3::UnitZ())); }

// Facing yaw -> forward / left unit vectors on the ground (forward +Z, left +X at yaw 0).
inline V3 forward_of(double yaw) { return V3(std::sin(yaw), 0.0, std::cos(yaw)); }
inline V3 left_of(double yaw) { return V3(std::cos(yaw), 0.0, -std::sin(yaw)); }

inline double wrap_angle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

inline double halflife_to_damping(double halflife) { return (4.0 * 0.69314718056) / (halflife + 1e-5); }

// Critically damped spring on a scalar (implicit, stable for any dt).
inline void spring_damper(double& x, double& v, double goal, double halflife, double dt) {
  const double y = halflife_to_damping(halflife) / 2.0;
  const double j0 = x - goal, j1 = v + j0 * y, eydt = std::exp(-y * dt);
  x = eydt * (j0 + j1 * dt) + goal;
  v = eydt * (v - j1 * y * dt);
}

// Holden's spring character update: velocity springs toward v_goal, position integrates exactly.
inline void spring_character(V3& x, V3& v, V3& a, const V3& v_goal, double halflife, double dt) {
  const double y = halflife_to_damping(halflife) / 2.0;
  const V3 j0 = v - v_goal, j1 = a + j0 * y;
  const double eydt = std::exp(-y * dt);
  x = eydt * (((-j1) / (y * y)) + ((-j0 - j1 * dt) / y)) + (j1 / (y * y)) + j0 / y + v_goal * dt + x;
  v = eydt * (j0 + j1 * dt) + v_goal;
  a = eydt * (a - j1 * y * dt);
}

}  // namespace mmrl::synth
