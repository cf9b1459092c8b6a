#include "shared/env/goal_task.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <cmath>

#include "shared/anim/rng.h"
#include "shared/db/features.h"

namespace mmrl {

std::vector<int> searchable_start_frames(const Database& db, const char* task) {
  std::vector<int> frames;
  for (int f = 0; f < db.frames; ++f)
    if (f < static_cast<int>(db.searchable.size()) && db.searchable[f]) frames.push_back(f);
  if (frames.empty()) throw std::invalid_argument(std::string(task) + ": the database has no searchable frame");
  return frames;
}

void reset_at_origin(Matcher& matcher, const std::vector<int>& start_frames, std::mt19937_64& g) {
  constexpr float kPi = 3.14159265358979f;
  const int frame = start_frames[rng::index(g, static_cast<int>(start_frames.size()))];
  const float yaw = rng::uniform(g, -kPi, kPi);
  matcher.reset(frame, Vec3::Zero(), yaw);
}

Vec3 sample_goal(float goal_area, float min_distance, std::mt19937_64& g) {
  const float h = 0.5f * goal_area;
  Vec3 goal;
  do {
    // One draw per statement (see spawn_obstacles): z first, as the native builds always drew.
    const float z = rng::uniform(g, -h, h);
    const float x = rng::uniform(g, -h, h);
    goal = Vec3(x, 0.0f, z);
  } while (goal.norm() < min_distance);
  return goal;
}

Vec2 goal_in_root_frame(const Matcher& matcher, const Vec3& goal) {
  const Vec3 l = matcher.to_local(goal);
  return Vec2(l.x(), l.z());
}

void finish_goal_step(float goal_distance, int t, float success_radius, float success_bonus, int max_steps,
                      StepInfo& info) {
  if (goal_distance < success_radius) {
    info.success = true;
    info.done = true;
    if (!info.action_invalid) info.reward += success_bonus;
  } else if (t >= max_steps) {
    info.timeout = true;
    info.done = true;
  }
}

namespace {

const Database& checked(const Database& db, const char* task) {
  if (db.frames <= 0) throw std::invalid_argument(std::string(task) + ": the database has no frames");
  if (db.feature_min.size() != static_cast<size_t>(feature::kDims) ||
      db.feature_max.size() != static_cast<size_t>(feature::kDims))
    throw std::invalid_argument(std::string(task) + ": the database has no feature_min/max (needed to clamp actions)");
  return db;
}

MatcherConfig searching_only_when_asked(MatcherConfig m) {
  m.search_interval = 0.0f;
  return m;
}

}  // namespace

GoalTask::GoalTask(const Database& db, const SearchIndex& index, MatcherConfig matcher, float step_seconds,
                   const char* task, MotionTerms terms)
    : db_(&checked(db, task)),
      index_(&index),
      task_(task),
      matcher_(db, index, searching_only_when_asked(matcher)),
      start_frames_(searchable_start_frames(db, task)),
      step_seconds_(step_seconds),
      frames_(step_seconds, db.fps),
      terms_(terms) {
  validate(terms_, task);
}

void GoalTask::start_episode(std::mt19937_64& g, float goal_area, float goal_min_distance) {
  reset_at_origin(matcher_, start_frames_, g);
  goal_ = sample_goal(goal_area, goal_min_distance, g);
  t_ = 0;
}

void GoalTask::start_episode_here(const Vec3& world_goal) {
  if (!world_goal.allFinite()) throw std::invalid_argument(std::string(task_) + ": the goal must be finite");
  goal_ = Vec3(world_goal.x(), 0.0f, world_goal.z());  // on the ground, as sample_goal draws it
  t_ = 0;
}

void GoalTask::observe_character_and_goal(float* obs, float goal_obs_scale) const {
  const float* c = matcher_.current_feature();
  for (int i = 0; i < feature::kCharacterDims; ++i) obs[i] = c[feature::kCharacterBegin + i];
  const Vec2 g = goal_local() * goal_obs_scale;
  obs[feature::kCharacterDims] = g.x();
  obs[feature::kCharacterDims + 1] = g.y();
}

ObservationLayout goal_task_layout(float goal_obs_scale, float step_seconds, float success_radius, int max_steps) {
  ObservationLayout l;
  l.slices.push_back({"character", 0, feature::kCharacterDims,
                      "c: normalized feature dims 0..14 of the frame playing: left foot position, right foot "
                      "position, left foot velocity, right foot velocity, hip velocity (x,y,z each, root frame)"});
  l.slices.push_back({"goal", feature::kCharacterDims, 2, "g: goal (x, z) in the root frame, metres * goal_obs_scale"});
  l.params.push_back({"goal_obs_scale", goal_obs_scale});
  l.params.push_back({"step_seconds", step_seconds});
  l.params.push_back({"success_radius", success_radius});
  l.params.push_back({"max_steps", max_steps});
  return l;
}

bool GoalTask::begin_step(const float* action, float* query27, StepInfo& info) {
  if (!begin_matching_step(*db_, matcher_, action, action_, query27, info)) return false;
  std::copy(query27, query27 + feature::kDims, query_);
  return true;
}

void GoalTask::start_step(const SearchResult& result, StepInfo& info) {
  terms_cost_ = 0.0f;
  apply_search_result(*db_, matcher_, result, query_, info, task_);
  frames_.start();
  if (info.action_invalid) return;
  // query_ holds c of the frame that played before the step; the frame now playing is the searched one
  // (or the same clip going on, whose c is that frame's next: a gap of about nothing).
  const float* c = matcher_.current_feature() + feature::kCharacterBegin;
  float gap = 0.0f;
  for (int i = 0; i < feature::kCharacterDims; ++i)
    gap += (c[i] - query_[feature::kCharacterBegin + i]) * (c[i] - query_[feature::kCharacterBegin + i]);
  terms_cost_ = terms_.transition_penalty * gap / feature::kCharacterDims;
}

void GoalTask::frame_played() {
  if (terms_.yaw_rate_penalty <= 0.0f) return;
  const float over = std::abs(db_->root_angular_velocities[matcher_.frame()].y()) - terms_.yaw_rate_limit;
  if (over > 0.0f) terms_cost_ += terms_.yaw_rate_penalty * over * over / frames_.per_step();
}

void GoalTask::finish_step(float success_radius, float success_bonus, int max_steps, StepInfo& info) {
  ++t_;
  // Ground distance only: the goal lies on the plane and the root stays at y = 0.
  const float d = goal_local().norm();
  if (!info.action_invalid) info.reward += std::exp(-d);
  if (info.collision)
    info.done = true;  // a collision ends the episode, and is no success
  else
    finish_goal_step(d, t_, success_radius, success_bonus, max_steps, info);
  if (!info.action_invalid) info.reward -= terms_cost_;
  if (info.success && terms_.arrival_speed_penalty > 0.0f)
    info.reward -= terms_.arrival_speed_penalty * db_->root_velocities[matcher_.frame()].squaredNorm();
}

}  // namespace mmrl
