#pragma once
// The plane target-location task of the paper: a bare plane with one target.
#include "shared/env/env.h"

namespace mmrl {

// The env searches itself once per step, so the matcher never searches on its own
// (search_interval is forced to 0). Default: fast path (root + frame index only);
// the web demo sets matcher.full_pose = true to see the pose.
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
  MatcherConfig matcher = plane_env_default_matcher();
};

// Observation: [c (15, normalized feature of the frame playing), g (2: goal x,z in root frame * goal_obs_scale)].
// Reward per step: exp(-|g|) (|g| = root ground distance to the goal after the step, metres);
// + success_bonus and done when |g| < success_radius; done (timeout) when t >= max_steps.
// A rejected (NaN/inf) action earns 0 and keeps playing the current frame for the step.
// Reset: random searchable frame, root at the origin with a random heading, goal uniform in
// the goal_area square centred on the start, at least goal_min_distance away.
class PlaneEnv : public Env {
 public:
  PlaneEnv(const Database& db, const SearchIndex& index, PlaneEnvConfig config = {});
  const ObservationLayout& observation_layout() const override { return layout_; }
  void reset(std::mt19937_64& rng) override;
  void observe(float* obs) const override;
  bool begin_step(const float* action, float* query27, StepInfo& info) override;
  void end_step(const SearchResult& result, StepInfo& info) override;
  Matcher& matcher() override { return matcher_; }
  const Matcher& matcher() const override { return matcher_; }
  std::string name() const override { return "plane"; }
  const SearchIndex* search_index() const override { return index_; }
  bool target(Vec3& world) const override { world = goal_; return true; }
  float step_seconds() const override { return config_.step_seconds; }

  void set_goal(const Vec3& world_goal) { goal_ = world_goal; }  // the page retargets on click
  const Vec3& goal() const { return goal_; }
  Vec2 goal_local() const;  // metres, root frame (x, z)
  int steps() const { return t_; }
  const PlaneEnvConfig& config() const { return config_; }

 private:
  const Database* db_;
  const SearchIndex* index_;
  PlaneEnvConfig config_;
  Matcher matcher_;
  ObservationLayout layout_;
  std::vector<int> start_frames_;  // searchable frames: reset picks one
  float query_[feature::kDims] = {};  // begin_step's query, for end_step
  Vec3 goal_ = Vec3::Zero();
  int t_ = 0;
};

// Clamps an action into the database's trajectory feature range; false on NaN/inf.
bool sanitize_action(const Database& db, const float* in12, float* out12);

// The two halves of an RL step that every task shares. begin: sanitize the action into t12 and
// build the query [c now, t]; false (info.action_invalid) when rejected. end: check the searched
// frame and transition to it (nothing for a rejected action); a frame the matcher may not go back
// to (Matcher::rewind_exclusion) is searched again with `query27`; `task` names the env in errors.
bool begin_matching_step(const Database& db, const Matcher& matcher, const float* action, float* t12,
                         float* query27, StepInfo& info);
void apply_search_result(const Database& db, Matcher& matcher, const SearchResult& result, const float* query27,
                         const StepInfo& info, const char* task);

}  // namespace mmrl
