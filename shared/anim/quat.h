#pragma once
// Quaternion helpers in the style of Holden's Motion-Matching code: plain functions.
#include <cmath>

#include "shared/anim/types.h"

namespace mmrl {

inline Quat quat_from_angle_axis(float angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisf(angle, axis.normalized()));
}

// Shortest-path equivalent of q relative to a reference (same hemisphere).
inline Quat quat_abs(const Quat& q) { return q.w() < 0.0f ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q; }

inline Quat quat_slerp(const Quat& a, const Quat& b, float t) { return a.slerp(t, b).normalized(); }

// Logarithm: rotation vector * 0.5 (Holden's quat_log).
inline Vec3 quat_log(const Quat& q_in, float eps = 1e-8f) {
  Quat q = q_in.normalized();
  float len = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (len < eps) return Vec3(q.x(), q.y(), q.z());
  float halfangle = std::acos(std::max(-1.0f, std::min(1.0f, q.w())));
  return halfangle * (Vec3(q.x(), q.y(), q.z()) / len);
}

inline Quat quat_exp(const Vec3& v, float eps = 1e-8f) {
  float halfangle = v.norm();
  if (halfangle < eps) return Quat(1.0f, v.x(), v.y(), v.z()).normalized();
  float c = std::cos(halfangle), s = std::sin(halfangle) / halfangle;
  return Quat(c, s * v.x(), s * v.y(), s * v.z());
}

// Rotation vector (axis * angle) <-> quaternion.
inline Vec3 quat_to_scaled_angle_axis(const Quat& q) { return 2.0f * quat_log(q); }
inline Quat quat_from_scaled_angle_axis(const Vec3& v) { return quat_exp(0.5f * v); }

// Rotation about Y only (heading) and its angle; forward is +Z.
inline Quat quat_from_heading(float yaw) { return quat_from_angle_axis(yaw, Vec3::UnitY()); }
inline float heading_of(const Quat& q) {
  Vec3 f = q * Vec3::UnitZ();
  return std::atan2(f.x(), f.z());
}
// Projects a rotation onto its heading (yaw) component.
inline Quat quat_heading_only(const Quat& q) { return quat_from_heading(heading_of(q)); }

// Angular velocity (rotation vector per second) taking a to b over dt, expressed in the parent frame.
inline Vec3 angular_velocity(const Quat& a, const Quat& b, float dt) {
  return quat_to_scaled_angle_axis(quat_abs(b * a.conjugate())) / dt;
}

}  // namespace mmrl
