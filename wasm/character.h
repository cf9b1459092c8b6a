#pragma once
// What the page animates: the task env (plane or obstacles) with a full-pose matcher.
// The page drives it per render frame rather than per RL step: act() sanitizes the
// action and searches (as the env's begin_step does), advance(dt) plays; the env's
// own observe() gives the policy its input, so observations match training exactly.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "shared/env/baseline.h"
#include "shared/env/env.h"
#include "shared/env/plane_env.h"
#if __has_include("shared/env/obstacle_env.h")
#include "shared/env/obstacle_env.h"
#include "shared/env/proposal_search.h"
#define MMRL_HAS_OBSTACLE_ENV 1
#endif

namespace mmrl {

class Character {
 public:
  struct ActResult {
    int frame = -1;
    float cost = 0.0f;
    bool rejected = false;  // NaN/inf action: not searched
  };
  struct Status {
    bool success = false, collision = false, timeout = false;
    int steps = 0;
  };

  Character(std::shared_ptr<const Database> db, std::shared_ptr<const SearchIndex> index, const std::string& mode,
            uint64_t seed);

  void reset(uint64_t seed);
  void set_goal(float x, float z);
  const ObservationLayout& observation_layout() const { return env_->observation_layout(); }
  const std::vector<float>& observe();

  ActResult act(const float* action12);
  // Obstacle task: the run-time search among `proposals` proposals around the policy's action
  // (shared/env/proposal_search.h): writes the action to play and returns which proposal it is
  // (0: the action itself). Throws in the plane task and for a NaN/inf action.
  int search_proposals(const float* action12, int proposals, float std_unit, float* out12);
  double last_lookahead_micros() const { return last_lookahead_us_; }
  void baseline_action(float* out12) const;
  void advance(float dt);
  // 3 future ground points (x,z) then 3 facing directions (x,z), in world, for an action.
  void trajectory_world(const float* action12, float* out12) const;

  const Matcher& matcher() const { return env_->matcher(); }
  float speed() const;          // m/s, root speed of the frame playing
  float goal_distance() const;  // m, on the ground
  Vec3 goal() const { return goal_; }
  Status status() const;
  const std::vector<float>& obstacles() const { return obstacles_; }  // n*3: x, z, radius
  void set_level(int level);  // obstacle task: curriculum level, applies from the next reset
  double last_search_micros() const { return last_search_us_; }
  const std::string& mode() const { return mode_; }

 private:
  std::shared_ptr<const Database> db_;
  std::shared_ptr<const SearchIndex> index_;
  std::string mode_;
  std::unique_ptr<Env> env_;
  PlaneEnv* plane_ = nullptr;
#ifdef MMRL_HAS_OBSTACLE_ENV
  ObstacleEnv* obstacle_ = nullptr;
  void update_obstacles();
#endif
  Vec3 goal_ = Vec3::Zero();
  std::vector<float> obs_;
  std::vector<float> obstacles_;
  int steps_ = 0;
  double last_search_us_ = 0.0;
  double last_lookahead_us_ = 0.0;
  std::mt19937_64 proposal_rng_;  // the search's samples; seeded by reset
  BaselineConfig baseline_;
};

}  // namespace mmrl
