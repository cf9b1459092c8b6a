#pragma once
// What the page animates: a task env (plane or obstacles) with a full-pose matcher, stepped with
// the env's own step: act() is begin_step + the search + start_step, play_frame() plays one
// database frame of that step (the env's play_frame), so frames, events and outcome are the ones
// training and evaluation see. In the plane task a person's clicks follow the page's click rules
// (shared/env/click_target.h): observe() gives the policy the goal as training presents it, and on
// arrival the character plays the arrival query until the next target (arrived(), arrival_action()).
// Every played frame goes through the motion-quality meter, per target (quality_json()).
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "shared/db/features.h"
#include "shared/env/baseline.h"
#include "shared/env/click_target.h"
#include "shared/env/obstacle_env.h"
#include "shared/env/plane_env.h"
#include "shared/env/proposal_search.h"
#include "shared/pose/display_pose.h"
#include "shared/quality/arrival_tracker.h"
#include "shared/quality/motion_quality.h"

namespace mmrl {

class Character {
 public:
  struct ActResult {
    int frame = -1;
    float cost = 0.0f;
    bool rejected = false;  // NaN/inf action: not searched, the frame playing keeps playing
  };

  Character(std::shared_ptr<const Database> db, std::shared_ptr<const SearchIndex> index, const std::string& mode,
            uint64_t seed);

  void reset(uint64_t seed);  // a new episode of the env, drawn from `seed`
  // Obstacle task: a new episode from where the character stands (ObstacleEnv::continue_episode:
  // pose and root kept, the discs laid out around it, the goal drawn around it or the one given),
  // drawn from `seed`. Throws in the plane task and while a step is playing.
  void continue_episode(uint64_t seed);
  void continue_episode(uint64_t seed, float goal_x, float goal_z);
  void set_goal(float x, float z);  // a new target: a new run of the quality meter and arrival tracker
  const ObservationLayout& observation_layout() const { return env_->observation_layout(); }
  // The policy's input: the env's observation, in the plane task with a far goal presented as
  // training presents goals (ClickTarget::observe).
  const std::vector<float>& observe();
  // Plane task: the target was within the success radius when a step ended (until the next
  // target); stopping: the arrival query plays, from then or from a braking run before it (both
  // false in the obstacle task, whose episodes end at the target).
  bool arrived() const { return plane_ && click_.reached(); }
  bool stopping() const { return plane_ && click_.stopping(); }
  // The arrival query (shared/env/arrival.h) for the goal now. Throws in the obstacle task.
  void arrival_action(float* out12) const;
  const ClickTargetRule& click_rule() const { return click_.rule(); }
  // Plane task: which controller plays (plane_click_rule: only a policy brakes early). Default: a policy.
  void set_policy_controller(bool policy);
  // {"quality": motion quality of the frames played since the last target or reset (its first
  //  kQualitySeconds), "arrival": the run towards that target} (shared/quality/quality_format.h).
  static constexpr double kQualitySeconds = 120.0;
  std::string quality_json() const;

  // Starts an RL step with this action. Throws while a step is still playing.
  ActResult act(const float* action12);
  // Plays one database frame of the step; true when the step is over (last_step() tells how).
  // Throws when no step is playing.
  bool play_frame();
  bool stepping() const { return stepping_; }
  const StepInfo& last_step() const { return last_; }  // of the last finished step
  int steps() const { return steps_; }                 // finished steps since reset
  float frame_seconds() const;                         // one database frame

  // Obstacle task: the run-time search among `proposals` proposals around the policy's action
  // (shared/env/proposal_search.h): writes the action to play and returns which proposal it is
  // (0: the action itself). Throws in the plane task and for a NaN/inf action.
  int search_proposals(const float* action12, int proposals, float std_unit, float* out12);
  double last_lookahead_micros() const { return last_lookahead_us_; }
  void baseline_action(float* out12) const;
  // The steering controller (shared/env/steering.h): desired world velocity (x, z) m/s and facing (x, z).
  void steering_action(float vx, float vz, float fx, float fz, float* out12) const;
  // 3 future ground points (x,z) then 3 facing directions (x,z), in world, for an action.
  void trajectory_world(const float* action12, float* out12) const;

  const Matcher& matcher() const { return env_->matcher(); }
  // The pose shown (shared/pose/display_pose.h): the animation with the feet locked on contacts (switchable).
  const DisplayPose& display() const { return display_; }
  void set_foot_lock(bool on) { display_.set_foot_lock(on); }
  void clear_foot_skate() { display_.clear_skate(); }
  const std::vector<float>& skin();  // joints * kSkinFloats, of the pose shown

  // The inspector: the query of the last search (its candidates: wasm/inspection.h). Throws before the first search.
  const float* last_query() const;
  float speed() const;          // m/s, root speed of the frame playing
  float goal_distance() const;  // m, on the ground
  Vec3 goal() const;
  const std::vector<float>& obstacles();  // n*3: x, z, radius (empty in the plane task)
  // Obstacle task: the observation the step playing (or the last one) started from, the very numbers
  // observe() gave the policy for it, and the root frame its sensor planes are laid in. Empty before
  // the episode's first act() and in the plane task.
  const std::vector<float>& step_observation() const { return step_obs_; }
  const ObstacleEnv::SensorFrame& step_sensor_frame() const { return step_frame_; }
  const SensorConfig* sensor_config() const { return obstacle_ ? &obstacle_->config().sensor : nullptr; }
  void set_level(int level);  // obstacle task: curriculum level, applies from the next reset or continue_episode
  double last_search_micros() const { return last_search_us_; }
  const std::string& mode() const { return mode_; }

 private:
  void start_run();
  void start_episode_state(uint64_t seed);  // what every new episode starts from (steps, timers, search samples)
  void continue_with(uint64_t seed, const Vec3* goal);

  std::shared_ptr<const Database> db_;
  std::shared_ptr<const SearchIndex> index_;
  std::string mode_;
  std::unique_ptr<Env> env_;
  PlaneEnv* plane_ = nullptr;
  ObstacleEnv* obstacle_ = nullptr;
  std::vector<float> obs_, obstacles_;
  bool obs_fresh_ = false;  // obs_ is the observation of the env as it is now
  std::vector<float> step_obs_;
  ObstacleEnv::SensorFrame step_frame_;
  StepInfo step_, last_;
  bool stepping_ = false;
  int steps_ = 0;
  double last_search_us_ = 0.0, last_lookahead_us_ = 0.0;
  std::mt19937_64 proposal_rng_;  // the search's samples; seeded by reset
  BaselineConfig baseline_;
  DisplayPose display_;
  std::vector<float> skin_;
  ClickTarget click_;
  QualityMeter meter_;
  ArrivalTracker tracker_;
  float last_query_[feature::kDims] = {};
  bool has_query_ = false;
};

}  // namespace mmrl
