#pragma once
// What every task's RL step shares (Env's begin_step / start_step / play_frame): the guard between
// a policy's raw action and the search, the query, the transition, and the step's frames.
#include <algorithm>
#include <cmath>

#include "shared/env/env.h"

namespace mmrl {

// Clamps an action into the database's trajectory feature range; false on NaN/inf.
bool sanitize_action(const Database& db, const float* in12, float* out12);

// begin_step: sanitize the action into t12 and build the query [c now, t]; false
// (info.action_invalid) when it is rejected.
bool begin_matching_step(const Database& db, const Matcher& matcher, const float* action, float* t12,
                         float* query27, StepInfo& info);
// start_step: check the searched frame and let the matcher take it as its own search would
// (Matcher::take_search_result with `query27`: no rewind, no transition to a frame next to the one
// playing); nothing for a rejected action; `task` names the env in errors.
void apply_search_result(const Database& db, Matcher& matcher, const SearchResult& result, const float* query27,
                         const StepInfo& info, const char* task);

// The frames of one RL step: step_seconds at the database rate (at least one), played one by one.
class StepFrames {
 public:
  StepFrames(float step_seconds, float fps)
      : per_step_(std::max(1, static_cast<int>(std::lround(step_seconds * fps)))), dt_(step_seconds / per_step_) {}
  void start() { left_ = per_step_; }
  // Seconds of the frame about to be played; counts it.
  float next() { --left_; return dt_; }
  bool done() const { return left_ <= 0; }
  int per_step() const { return per_step_; }
  int left() const { return left_; }
  float dt() const { return dt_; }

 private:
  int per_step_;
  float dt_;
  int left_ = 0;
};

}  // namespace mmrl
