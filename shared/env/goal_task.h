#pragma once
// What the two goal-reaching tasks (plane_env, obstacle_env) share: where an episode starts, where
// its goal lies, the goal as the policy sees it, and how a step ends.
#include <random>
#include <vector>

#include "shared/env/env.h"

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

}  // namespace mmrl
