#pragma once
// Fixed evaluation episodes measured for motion quality: every env plays with its full pose, each
// played frame goes through a QualityMeter and an ArrivalTracker, and the page's click rules
// (shared/env/click_target.h) play: the stop starts at the target or, braking, before it; once an
// episode reaches its target it goes on for `after_success` seconds, as the page plays it, so
// overshoot and coming to rest are measured. Episode i is reset with
// mt19937_64(seed + i): the same episodes as eval::evaluate (VecEnv seeds env i with seed + i), so
// success and time to target agree with it. With `foot_lock`, each played frame also goes through the
// page's DisplayPose (feet locked on contacts, shared/pose/display_pose.h) and a second meter measures
// the pose as shown.
#include <vector>

#include "native/eval/evaluate.h"
#include "native/tasks/task_env.h"
#include "shared/env/click_target.h"
#include "shared/pose/foot_lock.h"
#include "shared/quality/arrival_tracker.h"
#include "shared/quality/motion_quality.h"

namespace mmrl::eval {

struct QualityEvalOptions {
  int episodes = 100;
  uint64_t seed = 1000003;
  float after_success = 3.0f;  // s played under the arrival rule after success
  ClickTargetRule click = plane_click_rule(PlaneEnvConfig{});  // its present_distance is not used here
  ArrivalConfig arrival_config;
  QualityThresholds thresholds;
  bool foot_lock = true;  // also measure the pose as the page shows it, feet locked
  FootLockConfig foot_lock_config;
};

struct QualityEvalResult {
  MotionQuality motion;  // the animation as played
  MotionQuality shown;   // the pose shown with foot lock (empty without QualityEvalOptions::foot_lock)
  ArrivalSummary arrival;
  std::vector<ArrivalRun> runs;  // per episode
  double seconds = 0;            // wall time
};

// `make` must build envs with a target and MatcherConfig::full_pose on.
QualityEvalResult evaluate_quality(const tasks::EnvMaker& make, const eval::Controller& controller,
                                   const QualityEvalOptions& options);

}  // namespace mmrl::eval
