#pragma once
// Critically damped springs from Daniel Holden's Motion-Matching code (spring.h / controller.cpp),
// used by the baseline controller to predict a trajectory. Own namespace: the matcher may
// carry its own copies for inertialization.
#include <cmath>

#include "shared/anim/quat.h"

namespace mmrl::springs {

inline float halflife_to_damping(float halflife, float eps = 1e-5f) {
  return (4.0f * 0.69314718056f) / (halflife + eps);
}

// Rotation spring: x moves towards x_goal with angular velocity v (world rotation vector).
inline void simple_spring_damper_exact(Quat& x, Vec3& v, const Quat& x_goal, float halflife, float dt) {
  const float y = halflife_to_damping(halflife) / 2.0f;
  const Vec3 j0 = quat_to_scaled_angle_axis(quat_abs(x * x_goal.conjugate()));
  const Vec3 j1 = v + j0 * y;
  const float eydt = std::exp(-y * dt);
  x = (quat_from_scaled_angle_axis(eydt * (j0 + j1 * dt)) * x_goal).normalized();
  v = eydt * (v - j1 * y * dt);
}

// Position driven by a velocity spring (Holden's simulation_positions_update): the velocity
// tends to desired_velocity, position integrates it exactly.
inline void velocity_spring_position_update(Vec3& position, Vec3& velocity, Vec3& acceleration,
                                            const Vec3& desired_velocity, float halflife, float dt) {
  const float y = halflife_to_damping(halflife) / 2.0f;
  const Vec3 j0 = velocity - desired_velocity;
  const Vec3 j1 = acceleration + j0 * y;
  const float eydt = std::exp(-y * dt);
  const Vec3 position_prev = position;
  position = eydt * (((-j1) / (y * y)) + ((-j0 - j1 * dt) / y)) + (j1 / (y * y)) + j0 / y +
             desired_velocity * dt + position_prev;
  velocity = eydt * (j0 + j1 * dt) + desired_velocity;
  acceleration = eydt * (acceleration - j1 * y * dt);
}

}  // namespace mmrl::springs
