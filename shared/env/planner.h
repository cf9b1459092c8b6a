#pragma once
// A look-ahead controller for the obstacle task that cheats: it copies the environment (obstacles,
// their future motion, the matcher) and tries candidate headings before acting. It is not a
// policy a game could ship; it measures how much success this scene and database allow at all
// (an upper reference for the learned policy), and which information that success needs.
//
// Each call: for every candidate (a heading offset from the goal bearing and a speed, or stop),
// the baseline spring trajectory towards a sub-goal in that direction is played in a copy of the
// env for `horizon` steps (the sub-goal fixed in the world). The candidate scoring best acts now.
// Score: a collision costs `collision_cost` minus the steps survived; otherwise minus the distance
// to the goal at the end (a success scores best, earlier better).
#include <vector>

#include "shared/env/baseline.h"
#include "shared/env/obstacle_env.h"

namespace mmrl {

struct PlannerConfig {
  int horizon = 10;  // RL steps simulated per candidate (2 s at 0.2 s per step)
  std::vector<float> heading_offsets_deg = {0, 20, -20, 40, -40, 60, -60, 90, -90, 120, -120, 150, -150, 180};
  std::vector<float> speeds = {1.6f, 0.9f};  // m/s, baseline max_speed per heading
  bool stop_candidate = true;                // also try standing still
  float subgoal_distance = 3.0f;             // m along the candidate heading (0 deg: the goal itself)
  float collision_cost = 1000.0f;
  // > 0: a candidate heading along the character's current motion scores up to this much more
  // (metres of goal distance x cos of the angle). Keeps the choice of side round a disc steady from
  // step to step, which a policy cloning the planner can follow; 0 leaves the choice to the score alone.
  float momentum = 0.0f;
  // What the planner may know, to measure which information matters:
  bool assume_static = false;  // true: the obstacles are simulated as if they stood still
  float sight = 0.0f;          // > 0: only obstacles whose edge is within this many metres are simulated
};

void validate(const PlannerConfig& c);  // throws std::invalid_argument with the reason

// Action (12, normalized) chosen for `env` now. `env` is not changed.
void planner_action(const ObstacleEnv& env, const PlannerConfig& config, float* action12);

// A look-ahead that only chooses among a policy's own proposals (count x 12, normalized: its action
// first, then samples around it; proposal_search.h). Each is played in the imagined env, then the
// baseline on along its path's end direction (once per speed), for `horizon` steps, and scored as
// the planner scores its candidates. If the first survives the horizon it is the action (the rest
// are not played); else the best-scoring proposal is (the first on ties). Every action played is one
// the policy proposed. Writes it clamped to the database and returns its index; -1 (nothing
// written) if no proposal is finite. Needs config.speeds.
int choose_safe_proposal(const ObstacleEnv& env, const PlannerConfig& config, const float* proposals, int count,
                         float* action12);

}  // namespace mmrl
