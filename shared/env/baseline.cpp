// Baseline controller: spring-predicted trajectory straight to the target (see baseline.h).
#include "shared/env/baseline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/db/features.h"
#include "shared/env/action_codec.h"
#include "shared/matcher/spring.h"

namespace mmrl {

void baseline_action(const Matcher& m, const Vec3& world_goal, const BaselineConfig& config, float* action12) {
  if (!(config.max_speed >= 0.0f) || !(config.slow_radius > 0.0f) || !(config.velocity_halflife > 0.0f) ||
      !(config.rotation_halflife > 0.0f))
    throw std::invalid_argument("BaselineConfig: max_speed >= 0 and slow_radius, halflives > 0 required");
  const Database& db = m.database();
  const int f = m.frame();
  // Everything in the current root frame: the start is the origin facing +Z.
  Vec3 goal = m.to_local(world_goal);
  goal.y() = 0.0f;
  Vec3 position = Vec3::Zero(), velocity = db.root_velocities[f], acceleration = Vec3::Zero();
  velocity.y() = 0.0f;
  const Vec3 angular_velocity0 = db.root_angular_velocities[f];
  const float dt = static_cast<float>(feature::kTrajectoryOffsets[0]) / db.fps;

  Quat desired_rotation = Quat::Identity();
  float raw[ActionLayout::kSize];
  for (int i = 0; i < 3; ++i) {
    const Vec3 to_goal = goal - position;
    const float d = to_goal.norm();
    Vec3 desired_velocity = Vec3::Zero();
    if (d > 1e-4f) {
      desired_velocity = to_goal / d * (config.max_speed * std::min(1.0f, d / config.slow_radius));
      if (d > 1e-2f) desired_rotation = quat_from_heading(std::atan2(to_goal.x(), to_goal.z()));
    }
    velocity_spring_update(position, velocity, acceleration, desired_velocity, config.velocity_halflife, dt);
    // Rotations are predicted from the start state over (i+1)*dt, as in Holden's
    // trajectory_rotations_predict.
    Quat rotation = Quat::Identity();
    Vec3 angular_velocity = angular_velocity0;
    rotation_spring_update(rotation, angular_velocity, desired_rotation, config.rotation_halflife, (i + 1) * dt);
    const Vec3 dir = rotation * Vec3::UnitZ();
    raw[2 * i] = position.x();
    raw[2 * i + 1] = position.z();
    raw[6 + 2 * i] = dir.x();
    raw[6 + 2 * i + 1] = dir.z();
  }
  encode_action(db, raw, action12);
}

}  // namespace mmrl
