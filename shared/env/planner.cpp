// Look-ahead planner for the obstacle task (see planner.h).
#include "shared/env/planner.h"

#include "shared/db/features.h"
#include "shared/env/action_codec.h"
#include "shared/env/matching_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mmrl {
namespace {

constexpr float kPi = 3.14159265358979f;

// The world the planner imagines: the env, with only what the config lets it know.
ObstacleEnv imagined(const ObstacleEnv& env, const PlannerConfig& c) {
  ObstacleEnv sim = env;
  sim.drop_predicted_planes();  // stepped, never observed
  if (!c.assume_static && !(c.sight > 0.0f)) return sim;
  const Vec3 p = env.matcher().root_position();
  std::vector<Obstacle> known;
  for (Obstacle o : env.obstacles()) {
    if (c.assume_static) o.velocity.setZero();
    if (!(c.sight > 0.0f) || (o.position - Vec2(p.x(), p.z())).norm() - o.radius < c.sight) known.push_back(o);
  }
  sim.set_scene(std::move(known), env.goal());
  return sim;
}

// Plays the baseline towards `subgoal` (world) for up to `horizon` steps in `sim`; `first`, if
// given, is played instead of the baseline's first action.
float rollout_score(ObstacleEnv sim, const Vec3& subgoal, float speed, const PlannerConfig& c, float* first_action,
                    const float* first = nullptr) {
  BaselineConfig b;
  b.max_speed = speed;
  float action[ActionLayout::kSize];
  for (int k = 0; k < c.horizon; ++k) {
    if (k == 0 && first)
      std::copy(first, first + ActionLayout::kSize, action);
    else
      baseline_action(sim.matcher(), subgoal, b, action);
    if (k == 0) std::copy(action, action + ActionLayout::kSize, first_action);
    const StepInfo info = sim.step(action);
    if (info.collision) return -c.collision_cost + static_cast<float>(k);
    if (info.success) return 1.0f + static_cast<float>(c.horizon - k);
    if (info.done) break;
  }
  return -sim.goal_local().norm();
}

}  // namespace

void validate(const PlannerConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("PlannerConfig: " + what); };
  if (c.horizon < 1 || c.horizon > 1000) fail("horizon must be in 1..1000 steps");
  if (c.speeds.empty() && !c.stop_candidate) fail("no candidate: give speeds or the stop candidate");
  if (!c.speeds.empty() && c.heading_offsets_deg.empty()) fail("speeds need heading offsets");
  for (float s : c.speeds)
    if (!(s > 0.0f) || !std::isfinite(s)) fail("speeds must be > 0");
  for (float h : c.heading_offsets_deg)
    if (!std::isfinite(h)) fail("heading offsets must be finite");
  if (!(c.subgoal_distance > 0.0f) || !std::isfinite(c.subgoal_distance)) fail("subgoal_distance must be > 0");
  if (!std::isfinite(c.collision_cost) || !std::isfinite(c.sight)) fail("collision_cost and sight must be finite");
  if (!(c.momentum >= 0.0f) || !(c.momentum < 1.0f)) fail("momentum must be in [0, 1) (below the success score)");
}

namespace {

struct Candidate {
  float score;
  float action[ActionLayout::kSize];
};

// Plays candidates in `world` (the imagined env) for the character of `env`.
struct CandidateSet {
  const ObstacleEnv& env;
  const ObstacleEnv world;
  const PlannerConfig& c;
  Vec3 pos;
  Vec2 motion;
  bool moving;
  std::vector<Candidate> list;

  CandidateSet(const ObstacleEnv& e, const PlannerConfig& config) : env(e), world(imagined(e, config)), c(config) {
    pos = env.matcher().root_position();
    // Heading of the current motion (database root velocity of the frame playing), world frame.
    const Vec3 v = env.matcher().root_rotation() * env.matcher().database().root_velocities[env.matcher().frame()];
    motion = Vec2(v.x(), v.z());
    moving = c.momentum > 0.0f && motion.norm() > 0.2f;
  }

  void consider(const Vec3& subgoal, float speed, const float* first = nullptr) {
    Candidate k;
    k.score = rollout_score(world, subgoal, speed, c, k.action, first);
    const Vec2 dir(subgoal.x() - pos.x(), subgoal.z() - pos.z());
    if (moving && k.score > -c.collision_cost * 0.5f && dir.norm() > 1e-3f)
      k.score += c.momentum * dir.normalized().dot(motion.normalized());
    list.push_back(k);
  }

  // A given action (clean: sanitized) as a candidate: played first, then the baseline on along its
  // path's end direction, once per speed. Returns the best of those scores (a collision: below
  // -collision_cost / 2).
  float consider_action(const float* clean) {
    float world12[ActionLayout::kSize];
    action_to_world(env.matcher(), clean, world12);
    // Where the path is heading at its end (+40 -> +60 frames): a spring path bends late, so the
    // bearing of its last point alone would lag the heading it turns to.
    const Vec3 ahead(world12[4] - world12[2], 0.0f, world12[5] - world12[3]);
    const Vec3 on = ahead.norm() > 0.05f ? pos + ahead.normalized() * c.subgoal_distance : pos;  // else: stands
    float best = -std::numeric_limits<float>::infinity();
    for (float speed : c.speeds) {
      consider(on, speed, clean);
      best = std::max(best, list.back().score);
    }
    return best;
  }

  const Candidate& best() const {  // the first on ties
    const Candidate* chosen = &list.front();
    for (const Candidate& k : list)
      if (k.score > chosen->score) chosen = &k;
    return *chosen;
  }

  // The fixed candidates: for each speed, each heading offset, then the stop candidate.
  void add_fixed() {
    const Vec3 to_goal = env.goal() - pos;
    const float bearing = std::atan2(to_goal.x(), to_goal.z());
    for (float speed : c.speeds)
      for (float off : c.heading_offsets_deg) {
        const float h = bearing + off * kPi / 180.0f;
        const Vec3 subgoal = off == 0.0f ? env.goal() : pos + Vec3(std::sin(h), 0.0f, std::cos(h)) * c.subgoal_distance;
        consider(subgoal, speed);
      }
    if (c.stop_candidate) consider(pos, 0.0f);
  }
};

// What the env would play anyway (it clamps to the database's range): a teacher's label is then
// the executed action, not a request beyond what the database holds.
void clamp_to_database(const ObstacleEnv& env, float* action12) {
  float clamped[ActionLayout::kSize];
  if (sanitize_action(env.matcher().database(), action12, clamped))
    std::copy(clamped, clamped + ActionLayout::kSize, action12);
}

}  // namespace

void planner_action(const ObstacleEnv& env, const PlannerConfig& c, float* action12) {
  validate(c);
  CandidateSet set(env, c);
  set.add_fixed();
  const Candidate& chosen = set.best();
  std::copy(chosen.action, chosen.action + ActionLayout::kSize, action12);
  clamp_to_database(env, action12);
}

int choose_safe_proposal(const ObstacleEnv& env, const PlannerConfig& c, const float* proposals, int count,
                         float* action12) {
  validate(c);
  if (c.speeds.empty()) throw std::invalid_argument("choose_safe_proposal: needs speeds to continue a proposal at");
  CandidateSet set(env, c);
  int chosen = -1;
  float chosen_score = -std::numeric_limits<float>::infinity();
  float clean[ActionLayout::kSize];
  for (int k = 0; k < count; ++k) {
    if (!sanitize_action(env.matcher().database(), proposals + k * ActionLayout::kSize, clean)) continue;
    const float score = set.consider_action(clean);
    if (score > chosen_score) {
      chosen_score = score, chosen = k;
      std::copy(clean, clean + ActionLayout::kSize, action12);
    }
    if (k == 0 && score > -c.collision_cost * 0.5f) break;  // the first proposal survives: it is played
  }
  return chosen;
}

}  // namespace mmrl
