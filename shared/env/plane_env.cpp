// The plane target-location task: reset, observation, the split step, reward and termination.
#include "shared/env/plane_env.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/db/features.h"

namespace mmrl {
namespace {

const PlaneEnvConfig& checked(const PlaneEnvConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("PlaneEnvConfig: " + what); };
  if (!(c.step_seconds > 0.0f)) fail("step_seconds must be > 0");
  if (!(c.goal_area > 0.0f)) fail("goal_area must be > 0");
  // Rejection sampling needs room: the min distance must fit inside the square's half side.
  if (!(c.goal_min_distance >= 0.0f) || !(c.goal_min_distance < 0.5f * c.goal_area))
    fail("goal_min_distance must be in [0, goal_area / 2)");
  if (!(c.success_radius >= 0.0f)) fail("success_radius must be >= 0");
  if (!std::isfinite(c.success_bonus)) fail("success_bonus must be finite");
  if (c.max_steps <= 0) fail("max_steps must be > 0");
  if (!(c.goal_obs_scale > 0.0f) || !std::isfinite(c.goal_obs_scale)) fail("goal_obs_scale must be > 0");
  validate(c.terms, "PlaneEnvConfig");
  return c;
}

ObservationLayout plane_layout(const PlaneEnvConfig& c) {
  return goal_task_layout(c.goal_obs_scale, c.step_seconds, c.success_radius, c.max_steps);
}

}  // namespace

PlaneEnv::PlaneEnv(const Database& db, const SearchIndex& index, PlaneEnvConfig config)
    : GoalTask(db, index, checked(config).matcher, config.step_seconds, "PlaneEnv", config.terms), config_(config) {
  config_.matcher = matcher_.config();
  layout_ = plane_layout(config_);
}

void PlaneEnv::reset(std::mt19937_64& g) { start_episode(g, config_.goal_area, config_.goal_min_distance); }

void PlaneEnv::observe(float* obs) const { observe_character_and_goal(obs, config_.goal_obs_scale); }

bool PlaneEnv::play_frame(StepInfo& info) {
  matcher_.advance(frames_.next());
  frame_played();
  if (!frames_.done()) return false;
  finish_step(config_.success_radius, config_.success_bonus, config_.max_steps, info);
  return true;
}

}  // namespace mmrl
