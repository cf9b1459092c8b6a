#pragma once
// The plane target-location task of the paper: a bare plane with one target.
#include "shared/env/goal_task.h"
#include "shared/env/motion_terms.h"

namespace mmrl {

// The env searches itself once per step, so the matcher never searches on its own
// (search_interval is forced to 0). Default: fast path (root + frame index only);
// the page sets matcher.full_pose = true to see the pose.
inline MatcherConfig plane_env_default_matcher() {
  MatcherConfig m;
  m.search_interval = 0.0f;
  m.full_pose = false;
  return m;
}

struct PlaneEnvConfig {
  float step_seconds = 0.2f;
  float goal_area = 5.0f;          // goal sampled in goal_area x goal_area around the start
  float goal_min_distance = 1.0f;
  float success_radius = 0.5f;
  float success_bonus = 50.0f;  // > 1/(1-gamma): reaching must beat hovering near the goal collecting exp(-|g|)
  int max_steps = 200;             // timeout at t >= max_steps
  float goal_obs_scale = 0.2f;     // goal (m) is multiplied by this in the observation
  MotionTerms terms;               // reward terms beyond the paper's (0: off)
  MatcherConfig matcher = plane_env_default_matcher();
};

// Observation: [c (15, normalized feature of the frame playing), g (2: goal x,z in root frame * goal_obs_scale)].
// Reward per step: exp(-|g|) (|g| = root ground distance to the goal after the step, metres);
// + success_bonus and done when |g| < success_radius; done (timeout) when t >= max_steps; minus the
// motion terms (MotionTerms: 0 = the paper's reward).
// A rejected (NaN/inf) action earns 0 and keeps playing the current frame for the step.
// Reset: random searchable frame, root at the origin with a random heading, goal uniform in
// the goal_area square centred on the start, at least goal_min_distance away.
class PlaneEnv : public GoalTask {
 public:
  PlaneEnv(const Database& db, const SearchIndex& index, PlaneEnvConfig config = {});
  void reset(std::mt19937_64& rng) override;
  void observe(float* obs) const override;
  bool play_frame(StepInfo& info) override;
  std::string name() const override { return "plane"; }
  const PlaneEnvConfig& config() const { return config_; }

 private:
  PlaneEnvConfig config_;
};

}  // namespace mmrl
