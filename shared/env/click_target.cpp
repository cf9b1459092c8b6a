#include "shared/env/click_target.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mmrl {
namespace {

struct GoalSlot {
  int begin = -1;
  float scale = 0.0f;
};

// Where the layout keeps the goal and by how much it scales it (ObservationLayout names both).
GoalSlot goal_slot(const ObservationLayout& layout) {
  GoalSlot s;
  if (const ObservationLayout::Slice* goal = layout.find("goal"); goal && goal->size == 2) s.begin = goal->begin;
  for (const auto& p : layout.params)
    if (p.first == "goal_obs_scale") s.scale = static_cast<float>(p.second);
  if (s.begin < 0 || !(s.scale > 0.0f))
    throw std::invalid_argument("ClickTarget: the observation has no 2-number goal slice with a goal_obs_scale");
  return s;
}

}  // namespace

void present_goal(const ObservationLayout& layout, float distance, float* obs) {
  const GoalSlot s = goal_slot(layout);
  if (!(distance > 0.0f)) return;
  Vec2 g(obs[s.begin], obs[s.begin + 1]);
  const float d = g.norm() / s.scale;
  if (d <= distance) return;
  g *= distance / d;
  obs[s.begin] = g.x();
  obs[s.begin + 1] = g.y();
}

float training_goal_reach(float goal_area) { return 0.5f * goal_area * std::sqrt(2.0f); }

ClickTargetRule plane_click_rule(const PlaneEnvConfig& config, bool policy) {
  ClickTargetRule r;
  r.arrival.radius = config.success_radius;
  r.present_distance = training_goal_reach(config.goal_area);
  r.brake_seconds = policy ? 1.0f : 0.0f;  // measured on 6-30 m clicks (docs/POLICIES.md, "Clicks")
  return r;
}

void ClickTarget::set_brake_seconds(float seconds) {
  if (!(seconds >= 0.0f) || !std::isfinite(seconds)) throw std::invalid_argument("ClickTarget: brake_seconds must be finite and >= 0");
  rule_.brake_seconds = seconds;
}

ClickTarget::ClickTarget(ClickTargetRule rule) : rule_(rule) {
  if (!std::isfinite(rule.present_distance)) throw std::invalid_argument("ClickTarget: present_distance must be finite");
  if (!(rule.brake_seconds >= 0.0f) || !std::isfinite(rule.brake_seconds) || !(rule.rest_speed >= 0.0f))
    throw std::invalid_argument("ClickTarget: brake_seconds and rest_speed must be finite and >= 0");
  if (!(rule.arrival.radius >= 0.0f) || !(rule.arrival.reach > 0.0f))
    throw std::invalid_argument("ClickTarget: the arrival radius must be >= 0 and its reach > 0");
}

void ClickTarget::update(const GoalTask& env) {
  const Matcher& m = env.matcher();
  const float d = env.goal_local().norm();
  const float speed = m.database().root_velocities[m.frame()].norm();
  if (!reached_ && d < rule_.arrival.radius) reached_ = stopping_ = true;
  if (reached_) {
    // Real mocap has few standing frames and fewer small steps (CMU: a walk backwards or sideways),
    // so homing on the exact point from inside the radius walks off again after coming to rest.
    if (!standing_ && d < rule_.arrival.radius && speed < rule_.rest_speed) standing_ = true, stand_at_ = m.root_position();
    return;
  }
  if (!stopping_ && speed > rule_.brake_min_speed && d < 0.5f * rule_.brake_seconds * speed) stopping_ = true;
  else if (stopping_ && speed < rule_.rest_speed) stopping_ = false;  // stopped short: walk on
}

void ClickTarget::observe(const GoalTask& env, float* obs) const {
  env.observe(obs);
  present_goal(env.observation_layout(), rule_.present_distance, obs);
}

void ClickTarget::arrival_query(const GoalTask& env, float* action12) const {
  ArrivalRule r = rule_.arrival;
  r.reach = std::max(r.reach, std::min(env.goal_local().norm(), rule_.arrival_reach_max));
  arrival_action(env.matcher(), standing_ ? stand_at_ : env.goal(), r, action12);
}

}  // namespace mmrl
