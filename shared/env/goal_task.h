#pragma once
// What the two goal-reaching tasks (plane_env, obstacle_env) share: the matcher over the database,
// the observation layout, where an episode starts, where its goal lies, the goal as the policy sees
// it, the RL step up to its task-specific part, and how a step ends.
#include <random>
#include <vector>

#include "shared/db/features.h"
#include "shared/env/matching_step.h"
#include "shared/env/motion_terms.h"

namespace mmrl {

// The database's searchable frames, where episodes start; throws naming `task` if there are none.
std::vector<int> searchable_start_frames(const Database& db, const char* task);
// A random start frame and heading, root at the origin.
void reset_at_origin(Matcher& matcher, const std::vector<int>& start_frames, std::mt19937_64& g);
// Uniform in the goal_area square centred on the origin, at least min_distance from it.
Vec3 sample_goal(float goal_area, float min_distance, std::mt19937_64& g);
// The goal on the ground in the root frame (x, z), metres.
Vec2 goal_in_root_frame(const Matcher& matcher, const Vec3& goal);
// Call with info.reward set: success (goal_distance < success_radius; + success_bonus unless the
// action was rejected) or timeout (t >= max_steps) ends the episode.
void finish_goal_step(float goal_distance, int t, float success_radius, float success_bonus, int max_steps,
                      StepInfo& info);

// The layout both tasks start from: the slices c and g (GoalTask::observe_character_and_goal writes them)
// and the params goal_obs_scale, step_seconds, success_radius, max_steps.
ObservationLayout goal_task_layout(float goal_obs_scale, float step_seconds, float success_radius, int max_steps);

// The base of both tasks. Each RL step: begin_step sanitizes the action (kept in `action_`) and builds
// the query; start_step transitions to the searched frame; the task's play_frame plays the step's
// frames (frames_) and finishes the step (finish_step).
class GoalTask : public Env {
 public:
  const ObservationLayout& observation_layout() const override { return layout_; }
  bool begin_step(const float* action, float* query27, StepInfo& info) override;
  void start_step(const SearchResult& result, StepInfo& info) override;
  Matcher& matcher() override { return matcher_; }
  const Matcher& matcher() const override { return matcher_; }
  const SearchIndex* search_index() const override { return index_; }
  bool target(Vec3& world) const override { world = goal_; return true; }
  float step_seconds() const override { return step_seconds_; }

  void set_goal(const Vec3& world_goal) { goal_ = world_goal; }  // the page retargets on click
  const Vec3& goal() const { return goal_; }
  Vec2 goal_local() const { return goal_in_root_frame(matcher_, goal_); }  // metres, root frame (x, z)
  int steps() const { return t_; }

 protected:
  // `task` names the env in errors. The env searches once per step itself, so the matcher never
  // searches on its own (its search_interval is forced to 0).
  GoalTask(const Database& db, const SearchIndex& index, MatcherConfig matcher, float step_seconds, const char* task,
           MotionTerms terms = {});
  // A new episode: a random start frame and heading at the origin, a goal in the goal_area square.
  void start_episode(std::mt19937_64& g, float goal_area, float goal_min_distance);
  // A new episode from where the character stands (its pose and root kept), towards world_goal.
  void start_episode_here(const Vec3& world_goal);
  // obs[0..17): c of the frame playing, then the goal in the root frame * goal_obs_scale.
  void observe_character_and_goal(float* obs, float goal_obs_scale) const;
  // After each frame the step plays (matcher_ advanced): the yaw term of terms_.
  void frame_played();
  // The step's last frame has played: counts the step, adds exp(-|g|) to info.reward (nothing for a
  // rejected action) and ends the episode on a collision (info.collision), success or timeout; then takes
  // the step's motion terms off (a rejected action: none; the arrival term only on success).
  void finish_step(float success_radius, float success_bonus, int max_steps, StepInfo& info);

  const Database* db_;
  const SearchIndex* index_;
  const char* task_;
  Matcher matcher_;
  ObservationLayout layout_;
  std::vector<int> start_frames_;
  float step_seconds_;
  StepFrames frames_;
  float action_[ActionLayout::kSize] = {};  // the sanitized action of the step playing
  float query_[feature::kDims] = {};        // its query, for start_step
  Vec3 goal_ = Vec3::Zero();
  int t_ = 0;
  MotionTerms terms_;
  float terms_cost_ = 0.0f;  // the step's transition and yaw terms so far
};

}  // namespace mmrl
