// The plane target-location task: reset, observation, the split step, reward and termination.
#include "shared/env/plane_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/db/features.h"
#include "shared/env/goal_task.h"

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
  return c;
}

MatcherConfig env_matcher_config(const PlaneEnvConfig& c) {
  MatcherConfig m = c.matcher;
  m.search_interval = 0.0f;  // one search per RL step, done by the env
  return m;
}

const Database& checked(const Database& db) {
  if (db.frames <= 0) throw std::invalid_argument("PlaneEnv: the database has no frames");
  if (db.feature_min.size() != static_cast<size_t>(feature::kDims) ||
      db.feature_max.size() != static_cast<size_t>(feature::kDims))
    throw std::invalid_argument("PlaneEnv: the database has no feature_min/max (needed to clamp actions)");
  return db;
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
    : db_(&checked(db)),
      index_(&index),
      config_(checked(config)),
      matcher_(db, index, env_matcher_config(config_)),
      layout_(plane_layout(config_)) {
  config_.matcher = matcher_.config();
  start_frames_ = searchable_start_frames(db, "PlaneEnv");
}

void PlaneEnv::reset(std::mt19937_64& g) {
  reset_at_origin(matcher_, start_frames_, g);
  goal_ = sample_goal(config_.goal_area, config_.goal_min_distance, g);
  t_ = 0;
}

Vec2 PlaneEnv::goal_local() const { return goal_in_root_frame(matcher_, goal_); }

void PlaneEnv::observe(float* obs) const {
  const float* c = matcher_.current_feature();
  for (int i = 0; i < feature::kCharacterDims; ++i) obs[i] = c[feature::kCharacterBegin + i];
  Vec2 g = goal_local() * config_.goal_obs_scale;
  obs[feature::kCharacterDims] = g.x();
  obs[feature::kCharacterDims + 1] = g.y();
}

bool PlaneEnv::begin_step(const float* action, float* query27, StepInfo& info) {
  float t[ActionLayout::kSize];
  if (!begin_matching_step(*db_, matcher_, action, t, query27, info)) return false;
  std::copy(query27, query27 + feature::kDims, query_);
  return true;
}

void PlaneEnv::end_step(const SearchResult& result, StepInfo& info) {
  apply_search_result(*db_, matcher_, result, query_, info, "PlaneEnv");
  matcher_.advance(config_.step_seconds);
  ++t_;
  // Ground distance only: the goal lies on the plane and the root stays at y = 0.
  const float d = goal_local().norm();
  info.reward = info.action_invalid ? 0.0f : std::exp(-d);
  finish_goal_step(d, t_, config_.success_radius, config_.success_bonus, config_.max_steps, info);
}

}  // namespace mmrl
