#pragma once
// A person's target for a character playing a goal task (the page's plane mode, `mmrl click`): the
// two rules that make any click look like a target the policy was trained on.
// - Presentation: a far target is shown to the policy the way training shows goals (they lie in a
//   goal_area square, at most goal_area / sqrt(2) away): the goal in its observation is clamped to
//   `present_distance` along its direction, a carrot that stays ahead of the character until the
//   target itself is that close. The controller's trajectory is its own; only what it sees changes.
// - Arrival: once within the success radius when a step ends (the env's own success test), the
//   target is reached and the character plays the arrival query (shared/env/arrival.h) instead of
//   the controller's until the next target, on any controller that walks to targets. A policy
//   running in starts that stop sooner (`brake_seconds`): the data's stops from a run cover about a
//   metre, more than the radius. A stop that ends short of the radius hands back to the controller.
//   Once at rest inside the radius, the character stands where it is (standing()) until the next target.
#include "shared/env/arrival.h"
#include "shared/env/goal_task.h"
#include "shared/env/plane_env.h"

namespace mmrl {

struct ClickTargetRule {
  ArrivalRule arrival;
  float present_distance = 0.0f;  // m; <= 0: the goal is observed as it is
  // s: the stop starts once the target is nearer than speed * brake_seconds / 2 (the distance a
  // steady deceleration to rest in brake_seconds covers); 0: only at the radius.
  float brake_seconds = 0.0f;
  float brake_min_speed = 2.0f;  // m/s: only a run brakes early (a walk's stop fits the radius)
  float rest_speed = 0.2f;  // m/s: a stop slower than this outside the radius has ended short
  float arrival_reach_max = 0.6f;  // m: the arrival query's positions reach at most this far
};

// The farthest goal a plane task with this goal area trains on (the square's corner).
float training_goal_reach(float goal_area);

// Clamps the goal of an observation of this layout ("goal" slice, times its goal_obs_scale) to
// `distance` metres along its direction, in place (<= 0: unchanged). Throws if the layout has no goal.
void present_goal(const ObservationLayout& layout, float distance, float* obs);

// The page's rule for the plane task (the page, `mmrl click`, `mmrl eval`): the goal presented at
// most as far as training goals lie, arrival at the task's success radius; a policy brakes early, the
// baseline does not (its springs already slow its query down into the target; a policy was never
// asked to stop: its episodes end at the radius).
ClickTargetRule plane_click_rule(const PlaneEnvConfig& config, bool policy = true);

class ClickTarget {
 public:
  explicit ClickTarget(ClickTargetRule rule = {});
  const ClickTargetRule& rule() const { return rule_; }
  void set_brake_seconds(float seconds);  // the controller changed (plane_click_rule)

  void retarget() { reached_ = stopping_ = standing_ = false; }  // a new target: the controller acts again
  // When a step ends (and when a target is set): reached once the env's goal is within the radius
  // (it stays reached until the next target); the stop starts then, or sooner when braking.
  void update(const GoalTask& env);
  bool reached() const { return reached_; }
  bool stopping() const { return stopping_; }  // the arrival query plays, not the controller's
  // Reached and come to rest within the radius: the arrival query holds the character where it
  // stands (no corrective steps towards the exact point once it stands idle) until the next target.
  bool standing() const { return standing_; }

  // The env's observation with its goal ("goal" slice, times the layout's goal_obs_scale) presented.
  void observe(const GoalTask& env, float* obs) const;
  // The arrival query (12 normalized trajectory numbers) for the env's goal (or, standing, the spot
  // it stands on): its positions reach as far as the goal when the stop started further than the
  // rule's reach (a braking run).
  void arrival_query(const GoalTask& env, float* action12) const;

 private:
  ClickTargetRule rule_;
  bool reached_ = false, stopping_ = false, standing_ = false;
  Vec3 stand_at_ = Vec3::Zero();  // world: where it came to rest
};

}  // namespace mmrl
