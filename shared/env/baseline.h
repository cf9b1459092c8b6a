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
#include "shared/matcher/matcher.h"

namespace mmrl {

struct BaselineConfig {
  float max_speed = 1.6f;          // m/s desired walking speed
  float slow_radius = 1.0f;        // slow down near the target
  float velocity_halflife = 0.27f; // s
  float rotation_halflife = 0.27f; // s
};

// Action (12, normalized) that steers the matcher at `m` towards `world_goal`.
void baseline_action(const Matcher& m, const Vec3& world_goal, const BaselineConfig& config, float* action12);

}  // namespace mmrl
