#pragma once
// The moving-obstacles target-location task of the paper: the plane task plus 100 drifting
// discs, a local occupancy sensor in the observation, collisions that end the episode and a
// reward for trajectories that stay clear of the obstacles.
#include "shared/env/curriculum.h"
#include "shared/env/obstacle_hash.h"
#include "shared/env/goal_task.h"
#include "shared/env/motion_terms.h"
#include "shared/env/plane_env.h"
#include "shared/env/sensor.h"

namespace mmrl {

struct ObstacleEnvConfig {
  float step_seconds = 0.2f;
  float goal_min_distance = 1.0f;
  float success_radius = 0.5f;
  float success_bonus = 100.0f;  // > 2/(1-gamma): per-step reward is up to 2 with the hit term; reaching must pay more than loitering
  int max_steps = 1000;            // timeout at t >= max_steps
  float goal_obs_scale = 0.2f;     // goal (m) is multiplied by this in the observation
  float character_radius = 0.3f;   // the character is a disc of this radius for collisions
  bool hit_reward = true;          // false: the "no hit reward" ablation
  int level = kCurriculumMaxLevel; // curriculum level used by reset (speed factor, goal area)
  float hash_cell = 1.2f;          // spatial hash cell, metres
  ObstacleFieldConfig field;
  SensorConfig sensor;
  MatcherConfig matcher = plane_env_default_matcher();
  MotionTerms terms;               // reward terms beyond the paper's (0: off)
};

void validate(const ObstacleEnvConfig& c);  // throws std::invalid_argument with the reason
// The task's observation layout (what its policies take; a crowd member observes the same).
ObservationLayout obstacle_observation_layout(const ObstacleEnvConfig& c);

// Observation: [c (15), g (2, goal x,z in root frame * goal_obs_scale), o (sensor.size(), sensor.h)].
// Step: the searched frame plays for step_seconds frame by frame; obstacles move with it and after
// every played frame the character disc is tested against them: a collision ends the episode.
// Reward: exp(-|g|) + exp(-hits) with hit reward, exp(-|g|) without; hits = how many of the
// action's 3 future trajectory positions (denormalized, root frame -> world, obstacles as they
// are when the action is given) lie inside an obstacle. Success (|g| < success_radius, not
// colliding) adds success_bonus and ends; timeout at max_steps. A rejected action earns 0.
// Reset: as the plane task (goal in the level's goal area), then the obstacles, clear of
// start and goal, with speeds times the level's factor, in the arena centred on the start (the origin).
// continue_episode (the page): a new episode from where the character stands, by reset's rules
// around its root instead of the origin; training and evaluation always reset.
class ObstacleEnv : public GoalTask {
 public:
  ObstacleEnv(const Database& db, const SearchIndex& index, ObstacleEnvConfig config = {});
  // A copy is an independent world (the look-ahead planner plays copies); the spatial hashes
  // point into their own env's obstacles, so they are rebuilt rather than copied.
  ObstacleEnv(const ObstacleEnv& other);
  ObstacleEnv& operator=(const ObstacleEnv&) = delete;
  void reset(std::mt19937_64& rng) override;
  // A new episode that keeps the character's pose and root (the matcher is not reset): the arena is
  // recentred on the root, the goal drawn as reset draws it but around the root (or the one given),
  // and a new field spawned as reset spawns it (clear of the root and the goal, the level's speeds).
  // Call between steps (the page calls it when a step has ended).
  void continue_episode(std::mt19937_64& rng);
  void continue_episode(std::mt19937_64& rng, const Vec3& world_goal);
  void observe(float* obs) const override;
  bool begin_step(const float* action, float* query27, StepInfo& info) override;
  void start_step(const SearchResult& result, StepInfo& info) override;
  bool play_frame(StepInfo& info) override;
  std::string name() const override { return "obstacles"; }

  void set_level(int level);  // applies from the next reset or continue_episode
  int level() const { return config_.level; }
  // Hand-built scenes (tests, the page): replaces obstacles and goal now (the discs inside the arena).
  void set_scene(std::vector<Obstacle> obstacles, const Vec3& world_goal);
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  // Centre (x, z) of the arena whose walls the discs bounce off: the episode's start.
  const Vec2& arena_centre() const { return centre_; }
  bool colliding() const;  // the character disc overlaps an obstacle now
  // Trajectory positions of a (normalized) action inside obstacles now (clamped like a step).
  int count_hits(const float* action12) const;
  void sense(float* out) const;  // the sensor slice alone
  // The frame the sensor's grid is laid in: the root on the ground and its local +Z (forward) and
  // +X (left) as unit world (x, z) directions (what a view needs to draw the cells where they were sensed).
  struct SensorFrame {
    Vec2 root = Vec2::Zero(), forward = Vec2(0.0f, 1.0f), left = Vec2(1.0f, 0.0f);
  };
  SensorFrame sensor_frame() const;
  // Stops keeping the predicted obstacles of sensor.lookahead (a world that is stepped but never
  // observed, like the planner's copies, saves that work); observe/sense then throw.
  void drop_predicted_planes();
  const ObstacleEnvConfig& config() const { return config_; }

 private:
  void rebuild_hash();

  ObstacleEnvConfig config_;
  Vec2 centre_ = Vec2::Zero();  // of the arena
  std::vector<Obstacle> obstacles_;
  ObstacleHash hash_;
  // sensor.lookahead: the obstacles moved on by each lookahead time, and their hashes.
  std::vector<std::vector<Obstacle>> future_;
  std::vector<ObstacleHash> future_hash_;
  bool predicted_planes_ = true;
  mutable std::vector<int> scratch_;
  int pending_hits_ = 0;  // of the action given in begin_step
};

}  // namespace mmrl
