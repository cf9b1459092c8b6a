#pragma once
// How a run towards one target ends, measured on the frames played: success and time to target,
// overshoot past the target, and whether the character then comes to rest. The player says when
// the target is reached (its own rule: the env's success test at an RL step); the tracker times it.
#include <vector>

#include "shared/anim/types.h"
#include "shared/quality/distribution.h"

namespace mmrl {

struct ArrivalConfig {
  float near_radius = 1.0f;   // m: overshoot is measured past the target along the approach from here
  float settle_speed = 0.2f;  // m/s: slower than this is at rest
  float settle_hold = 0.5f;   // s the root must stay at rest to count as settled
  float settle_window = 2.0f; // s after success within which a settled run settles
};

struct ArrivalRun {
  bool success = false;
  double time_to_target = 0;  // s from the start of the run
  bool near = false;          // came within near_radius
  double overshoot = 0;       // m: furthest the root went past the target along the approach direction
  bool settled = false;       // at rest within settle_window of success (and stayed so for settle_hold)
  double settle_seconds = -1; // s after success when it came to rest (-1: never)
  double final_distance = 0;  // m, at the last frame played
  double final_speed = 0;     // m/s, ground speed of the root at the last frame played
  double speed_after_settle = 0;  // m/s, fastest after it settled (0: stood still)
  double seconds = 0;         // s played in the run
};

class ArrivalTracker {
 public:
  explicit ArrivalTracker(float fps, ArrivalConfig config = {});
  void begin(const Vec3& goal, const Vec3& root_position);  // a new target: a new run
  void add_frame(const Vec3& root_position);               // each played frame
  void mark_success();                                      // the player's success rule fired now
  const ArrivalRun& run() const { return run_; }
  bool succeeded() const { return run_.success; }
  const ArrivalConfig& config() const { return config_; }

 private:
  float fps_;
  ArrivalConfig config_;
  ArrivalRun run_;
  Vec3 goal_ = Vec3::Zero(), prev_ = Vec3::Zero(), approach_ = Vec3::Zero();
  int frames_ = 0;
  double rest_since_ = -1;  // s: start of the current stretch at rest (-1: moving)
  double settled_at_ = -1;
};

struct ArrivalSummary {
  int runs = 0, successes = 0, near = 0, settled = 0;
  double success_ratio = 0;
  double settled_ratio = 0;        // of the successful runs
  Distribution time_to_target;     // successful runs
  Distribution overshoot;          // runs that came near
  Distribution settle_seconds;     // settled runs
  Distribution final_distance;     // successful runs
  Distribution speed_after_settle; // settled runs
};

ArrivalSummary summarize_arrivals(const std::vector<ArrivalRun>& runs);

}  // namespace mmrl
