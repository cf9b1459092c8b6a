#include "shared/crowd/crowd_member.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "shared/anim/rng.h"
#include "shared/db/features.h"

namespace mmrl {

CrowdMember::CrowdMember(const Database& db, const SearchIndex& index, const CrowdConfig& config,
                         const MemberField& field, int self, float max_speed)
    : GoalTask(db, index, config.task.matcher, config.task.step_seconds, "CrowdMember"),
      config_(&config), field_(&field), self_(self), avoidance_(config.avoidance),
      sensor_(config.task.sensor, max_speed) {
  layout_ = obstacle_observation_layout(config.task);
}

void CrowdMember::reset(std::mt19937_64& g) {
  constexpr float kPi = 3.14159265358979f;
  const int frame = start_frames_[rng::index(g, static_cast<int>(start_frames_.size()))];
  const float yaw = rng::uniform(g, -kPi, kPi);
  place(frame, matcher_.root_position(), yaw, goal_);
}

void CrowdMember::place(int frame, const Vec3& position, float yaw, const Vec3& goal) {
  matcher_.reset(frame, position, yaw);
  goal_ = goal;
  t_ = 0;
}

Vec2 CrowdMember::velocity() const {
  const Vec3 v = matcher_.root_rotation() * db_->root_velocities[matcher_.frame()];
  return Vec2(v.x(), v.z());
}

void CrowdMember::observe(float* obs) const {
  const float* c = matcher_.current_feature();
  for (int i = 0; i < feature::kCharacterDims; ++i) obs[i] = c[feature::kCharacterBegin + i];
  Vec2 g = goal_local();
  const float d = g.norm();
  if (d > config_->goal_horizon) g *= config_->goal_horizon / d;
  obs[feature::kCharacterDims] = g.x() * config_->task.goal_obs_scale;
  obs[feature::kCharacterDims + 1] = g.y() * config_->task.goal_obs_scale;
  float* o = obs + feature::kCharacterDims + 2;
  if (!avoidance_) {
    std::fill(o, o + config_->task.sensor.size(), 0.0f);
    return;
  }
  const Vec3 f = matcher_.root_rotation() * Vec3::UnitZ(), l = matcher_.root_rotation() * Vec3::UnitX();
  const Vec3 p = matcher_.root_position();
  sensor_.sense(*field_, self_, Vec2(p.x(), p.z()), Vec2(f.x(), f.z()).normalized(), Vec2(l.x(), l.z()).normalized(), o);
}

bool CrowdMember::play_frame(StepInfo& info) {
  matcher_.advance(frames_.next());
  if (!frames_.done()) return false;
  // No bonus, no timeout: a member walks on; reaching the goal is the crowd's to act on.
  finish_step(config_->success_radius, 0.0f, INT_MAX, info);
  return true;
}

}  // namespace mmrl
