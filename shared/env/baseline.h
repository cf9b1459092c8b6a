#pragma once
// The controller a game would ship without RL: a critically damped spring trajectory
// (Holden-style velocity/rotation springs) heading straight for the target, turned into
// the 12 normalized trajectory numbers the matcher takes.
#include "shared/env/env.h"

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
