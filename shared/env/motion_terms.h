#pragma once
// Reward terms beyond the paper's that keep a policy's motion on the data (docs/POLICIES.md, "plane").
// 0 = off: the paper's reward. Both goal tasks take them (PlaneEnvConfig::terms, ObstacleEnvConfig::terms).

namespace mmrl {

struct MotionTerms {
  // x mean squared jump of c (15 normalized dims) at the step's transition: what the inertialization must
  // carry the planted feet and the root across.
  float transition_penalty = 0.0f;
  // x mean over the step's frames of (|yaw rate| - yaw_rate_limit)^2 where above it (rad/s): turns faster
  // than the data's p99 stay as rare as in the data.
  float yaw_rate_penalty = 0.0f;
  float yaw_rate_limit = 1.5f;
  float arrival_speed_penalty = 0.0f;  // x root speed^2 (m/s) at success
};

// Throws std::invalid_argument naming `who` and the bad term (negative or not finite).
void validate(const MotionTerms& terms, const char* who);

}  // namespace mmrl
