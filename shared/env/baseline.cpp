// Baseline controller: spring-predicted trajectory straight to the target (see baseline.h).
#include "shared/env/baseline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/env/action_codec.h"

namespace mmrl {

void check_springs(const BaselineConfig& config) {
  if (!(config.max_speed >= 0.0f) || !(config.slow_radius > 0.0f) || !(config.velocity_halflife > 0.0f) ||
      !(config.rotation_halflife > 0.0f))
    throw std::invalid_argument("BaselineConfig: max_speed >= 0 and slow_radius, halflives > 0 required");
}

void encode_spring_trajectory(const Matcher& m, const float* raw12, float* action12) {
  encode_action(m.database(), raw12, action12);
}

void baseline_action(const Matcher& m, const Vec3& world_goal, const BaselineConfig& config, float* action12) {
  // Everything in the current root frame: the start is the origin facing +Z.
  Vec3 goal = m.to_local(world_goal);
  goal.y() = 0.0f;
  spring_trajectory_action(m, config, [&](int, const Vec3& position, const Quat& facing) {
    SpringDesire d;
    d.rotation = facing;
    const Vec3 to_goal = goal - position;
    const float dist = to_goal.norm();
    if (dist > 1e-4f) {
      d.velocity = to_goal / dist * (config.max_speed * std::min(1.0f, dist / config.slow_radius));
      if (dist > 1e-2f) d.rotation = quat_from_heading(std::atan2(to_goal.x(), to_goal.z()));
    }
    return d;
  }, action12);
}

}  // namespace mmrl
