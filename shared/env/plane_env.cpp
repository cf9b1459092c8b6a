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
  if (!(c.transition_penalty >= 0.0f) || !std::isfinite(c.transition_penalty)) fail("transition_penalty must be >= 0");
  if (!(c.arrival_speed_penalty >= 0.0f) || !std::isfinite(c.arrival_speed_penalty))
    fail("arrival_speed_penalty must be >= 0");
  if (!(c.yaw_rate_penalty >= 0.0f) || !std::isfinite(c.yaw_rate_penalty)) fail("yaw_rate_penalty must be >= 0");
  if (!(c.yaw_rate_limit >= 0.0f) || !std::isfinite(c.yaw_rate_limit)) fail("yaw_rate_limit must be >= 0");
  return c;
}

ObservationLayout plane_layout(const PlaneEnvConfig& c) {
  ObservationLayout l;
  l.slices.push_back({"character", 0, feature::kCharacterDims,
                      "c: normalized feature dims 0..14 of the frame playing: left foot position, right foot "
                      "position, left foot velocity, right foot velocity, hip velocity (x,y,z each, root frame)"});
  l.slices.push_back({"goal", feature::kCharacterDims, 2,
                      "g: goal (x, z) in the root frame, metres * goal_obs_scale"});
  l.params.push_back({"goal_obs_scale", c.goal_obs_scale});
  l.params.push_back({"step_seconds", c.step_seconds});
  l.params.push_back({"success_radius", c.success_radius});
  l.params.push_back({"max_steps", c.max_steps});
  return l;
}

}  // namespace

PlaneEnv::PlaneEnv(const Database& db, const SearchIndex& index, PlaneEnvConfig config)
    : GoalTask(db, index, checked(config).matcher, config.step_seconds, "PlaneEnv"), config_(config) {
  config_.matcher = matcher_.config();
  layout_ = plane_layout(config_);
}

void PlaneEnv::reset(std::mt19937_64& g) { start_episode(g, config_.goal_area, config_.goal_min_distance); }

void PlaneEnv::start_step(const SearchResult& result, StepInfo& info) {
  penalty_ = 0.0f;
  GoalTask::start_step(result, info);
  if (info.action_invalid) return;
  // query_ holds c of the frame that played before the step; the frame now playing is the searched one
  // (or the same clip going on, whose c is that frame's next: a gap of about nothing).
  const float* c = matcher_.current_feature() + feature::kCharacterBegin;
  float gap = 0.0f;
  for (int i = 0; i < feature::kCharacterDims; ++i)
    gap += (c[i] - query_[feature::kCharacterBegin + i]) * (c[i] - query_[feature::kCharacterBegin + i]);
  penalty_ = config_.transition_penalty * gap / feature::kCharacterDims;
}

void PlaneEnv::observe(float* obs) const { observe_character_and_goal(obs, config_.goal_obs_scale); }

bool PlaneEnv::play_frame(StepInfo& info) {
  matcher_.advance(frames_.next());
  if (config_.yaw_rate_penalty > 0.0f) {
    const float over = std::abs(db_->root_angular_velocities[matcher_.frame()].y()) - config_.yaw_rate_limit;
    if (over > 0.0f) penalty_ += config_.yaw_rate_penalty * over * over / frames_.per_step();
  }
  if (!frames_.done()) return false;
  finish_step(config_.success_radius, config_.success_bonus, config_.max_steps, info);
  if (!info.action_invalid) info.reward -= penalty_;
  if (info.success && config_.arrival_speed_penalty > 0.0f)
    info.reward -= config_.arrival_speed_penalty * db_->root_velocities[matcher_.frame()].squaredNorm();
  return true;
}

}  // namespace mmrl
