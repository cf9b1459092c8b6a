#pragma once
// The controller a game would ship without RL: a critically damped spring trajectory
// (Holden-style velocity/rotation springs) heading straight for the target, turned into
// the 12 normalized trajectory numbers the matcher takes.
//
// Stateless: each call starts the springs from the frame now playing (database root
// velocity and angular velocity of matcher.frame(), zero acceleration) in the root's local
// frame, and predicts +20/+40/+60 frames. The desired velocity of each prediction interval
// points from the predicted position at its start to the goal, with speed
// max_speed * min(1, distance / slow_radius), so the trajectory shortens and stops on the
// target; the desired facing is that direction (kept when the goal is reached).
#include "shared/db/features.h"
#include "shared/matcher/matcher.h"
#include "shared/matcher/spring.h"

namespace mmrl {

struct BaselineConfig {
  float max_speed = 1.6f;          // m/s desired walking speed
  float slow_radius = 1.0f;        // slow down near the target
  float velocity_halflife = 0.27f; // s
  float rotation_halflife = 0.27f; // s
};

// Action (12, normalized) that steers the matcher at `m` towards `world_goal`.
void baseline_action(const Matcher& m, const Vec3& world_goal, const BaselineConfig& config, float* action12);

// The springs both controllers share (baseline.h's and steering.h's). For each of the 3 prediction intervals,
// desire(i, position, rotation) gives the desired velocity and facing in the root frame from the predicted
// position at the interval's start and the desired facing so far; the springs start from the frame playing.
struct SpringDesire {
  Vec3 velocity = Vec3::Zero();
  Quat rotation = Quat::Identity();
};
template <class Desire>
void spring_trajectory_action(const Matcher& m, const BaselineConfig& config, Desire desire, float* action12);
void check_springs(const BaselineConfig& config);  // throws std::invalid_argument on a bad config
void encode_spring_trajectory(const Matcher& m, const float* raw12, float* action12);

template <class Desire>
void spring_trajectory_action(const Matcher& m, const BaselineConfig& config, Desire desire, float* action12) {
  check_springs(config);
  const Database& db = m.database();
  const int f = m.frame();
  Vec3 position = Vec3::Zero(), velocity = db.root_velocities[f], acceleration = Vec3::Zero();
  velocity.y() = 0.0f;
  const Vec3 angular_velocity0 = db.root_angular_velocities[f];
  const float dt = static_cast<float>(feature::kTrajectoryOffsets[0]) / db.fps;
  Quat desired_rotation = Quat::Identity();
  float raw[12];
  for (int i = 0; i < 3; ++i) {
    const SpringDesire d = desire(i, position, desired_rotation);
    desired_rotation = d.rotation;
    velocity_spring_update(position, velocity, acceleration, d.velocity, config.velocity_halflife, dt);
    // Rotations are predicted from the start state over (i+1)*dt, as in Holden's trajectory_rotations_predict.
    Quat rotation = Quat::Identity();
    Vec3 angular_velocity = angular_velocity0;
    rotation_spring_update(rotation, angular_velocity, desired_rotation, config.rotation_halflife, (i + 1) * dt);
    const Vec3 dir = rotation * Vec3::UnitZ();
    raw[2 * i] = position.x();
    raw[2 * i + 1] = position.z();
    raw[6 + 2 * i] = dir.x();
    raw[6 + 2 * i + 1] = dir.z();
  }
  encode_spring_trajectory(m, raw, action12);
}

}  // namespace mmrl
