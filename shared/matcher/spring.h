#pragma once
// Critically damped springs and inertialization offsets (after Holden's spring.h / controller.cpp):
// plain inline functions on Eigen vectors.
#include <cmath>

#include "shared/anim/quat.h"

namespace mmrl {

inline float halflife_to_damping(float halflife, float eps = 1e-5f) { return (4.0f * 0.69314718056f) / (halflife + eps); }
inline float fast_negexp(float x) { return 1.0f / (1.0f + x + 0.48f * x * x + 0.235f * x * x * x); }

// Decays x (and its velocity v) towards zero, exactly, over dt.
inline void decay_spring_damper_exact(Vec3& x, Vec3& v, float halflife, float dt) {
  const float y = halflife_to_damping(halflife) / 2.0f;
  const Vec3 j1 = v + x * y;
  const float eydt = std::exp(-y * dt);
  x = eydt * (x + j1 * dt);
  v = eydt * (v - j1 * y * dt);
}

// Velocity spring towards a goal velocity (Holden's simple_spring_damper_exact on x = velocity).
inline void velocity_spring_update(Vec3& position, Vec3& velocity, Vec3& acceleration, const Vec3& goal_velocity,
                                   float halflife, float dt) {
  const float y = halflife_to_damping(halflife) / 2.0f;
  const Vec3 j0 = velocity - goal_velocity;
  const Vec3 j1 = acceleration + j0 * y;
  const float eydt = std::exp(-y * dt);
  position = eydt * (((-j1) / (y * y)) + ((-j0 - j1 * dt) / y)) + (j1 / (y * y)) + j0 / y + goal_velocity * dt + position;
  velocity = eydt * (j0 + j1 * dt) + goal_velocity;
  acceleration = eydt * (acceleration - j1 * y * dt);
}

// Rotation spring towards a goal rotation; angular velocity as a rotation vector per second.
inline void rotation_spring_update(Quat& rotation, Vec3& angular_velocity, const Quat& goal, float halflife, float dt) {
  const float y = halflife_to_damping(halflife) / 2.0f;
  const Vec3 j0 = quat_to_scaled_angle_axis(quat_abs(rotation * goal.conjugate()));
  const Vec3 j1 = angular_velocity + j0 * y;
  const float eydt = std::exp(-y * dt);
  rotation = (quat_from_scaled_angle_axis(eydt * (j0 + j1 * dt)) * goal).normalized();
  angular_velocity = eydt * (angular_velocity - j1 * y * dt);
}

// On a transition from src to dst the offset absorbs the difference so the output
// (offset + animation) stays where it was, with the same velocity.
inline void inertialize_transition(Vec3& off_x, Vec3& off_v, const Vec3& src_x, const Vec3& src_v,
                                   const Vec3& dst_x, const Vec3& dst_v) {
  off_x = (off_x + src_x) - dst_x;
  off_v = (off_v + src_v) - dst_v;
}

// Rotation offsets are stored as scaled angle-axis (applied on the left: out = exp(off) * in).
inline void inertialize_transition(Vec3& off_r, Vec3& off_w, const Quat& src_r, const Vec3& src_w,
                                   const Quat& dst_r, const Vec3& dst_w) {
  off_r = quat_to_scaled_angle_axis(quat_abs(quat_from_scaled_angle_axis(off_r) * src_r * dst_r.conjugate()));
  off_w = (off_w + src_w) - dst_w;
}

}  // namespace mmrl
