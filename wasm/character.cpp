#include "wasm/character.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "shared/env/action_codec.h"

namespace mmrl {

Character::Character(std::shared_ptr<const Database> db, std::shared_ptr<const SearchIndex> index,
                     const std::string& mode, uint64_t seed)
    : db_(std::move(db)), index_(std::move(index)), mode_(mode) {
  if (mode == "plane") {
    PlaneEnvConfig config;
    config.matcher.full_pose = true;  // the page shows the pose; the trainer uses the fast path
    config.matcher.search_interval = 0.0f;
    auto env = std::make_unique<PlaneEnv>(*db_, *index_, config);
    plane_ = env.get();
    env_ = std::move(env);
  } else if (mode == "obstacles") {
#ifdef MMRL_HAS_OBSTACLE_ENV
    ObstacleEnvConfig config;
    config.matcher.full_pose = true;
    config.matcher.search_interval = 0.0f;
    auto env = std::make_unique<ObstacleEnv>(*db_, *index_, config);
    obstacle_ = env.get();
    env_ = std::move(env);
#else
    throw std::invalid_argument("Character: the obstacle task is not in this build");
#endif
  } else {
    throw std::invalid_argument("Character: mode must be 'plane' or 'obstacles', got '" + mode + "'");
  }
  obs_.resize(env_->observation_size());
  reset(seed);
}

void Character::reset(uint64_t seed) {
  std::mt19937_64 rng(seed);
  env_->reset(rng);
  if (!env_->target(goal_)) goal_ = Vec3::Zero();
  steps_ = 0;
  last_search_us_ = last_lookahead_us_ = 0.0;
  proposal_rng_.seed(seed ^ 0x9e3779b97f4a7c15ull);
#ifdef MMRL_HAS_OBSTACLE_ENV
  update_obstacles();
#endif
}

#ifdef MMRL_HAS_OBSTACLE_ENV
void Character::update_obstacles() {
  obstacles_.clear();
  if (!obstacle_) return;
  for (const Obstacle& o : obstacle_->obstacles()) {
    obstacles_.push_back(o.position.x());
    obstacles_.push_back(o.position.y());
    obstacles_.push_back(o.radius);
  }
}
#endif

void Character::set_goal(float x, float z) {
  if (!std::isfinite(x) || !std::isfinite(z)) throw std::invalid_argument("setGoal: x and z must be finite");
  goal_ = Vec3(x, 0.0f, z);
  if (plane_) plane_->set_goal(goal_);
#ifdef MMRL_HAS_OBSTACLE_ENV
  if (obstacle_) obstacle_->set_goal(goal_);
#endif
}

const std::vector<float>& Character::observe() {
  env_->observe(obs_.data());
  return obs_;
}

Character::ActResult Character::act(const float* action12) {
  ActResult r;
  float clean[ActionLayout::kSize];
  ++steps_;
  Matcher& m = env_->matcher();
  if (!sanitize_action(*db_, action12, clean)) {
    r.rejected = true;  // as in training: not searched, the current frame keeps playing
    r.frame = m.frame();
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const SearchResult s = m.search_and_transition(clean);
  last_search_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  r.frame = s.frame;
  r.cost = s.cost;
  return r;
}

int Character::search_proposals(const float* action12, int proposals, float std_unit, float* out12) {
#ifdef MMRL_HAS_OBSTACLE_ENV
  if (!obstacle_) throw std::invalid_argument("searchProposals: only the obstacle task has a look-ahead");
  ProposalSearchConfig c;
  c.proposals = proposals;
  c.std_unit = std_unit;
  const auto t0 = std::chrono::steady_clock::now();
  const int k = mmrl::search_proposals(*obstacle_, c, action12, proposal_rng_, out12);
  last_lookahead_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return k;
#else
  (void)action12, (void)proposals, (void)std_unit, (void)out12;
  throw std::invalid_argument("searchProposals: the obstacle task is not in this build");
#endif
}

void Character::baseline_action(float* out12) const { mmrl::baseline_action(matcher(), goal_, baseline_, out12); }

void Character::advance(float dt) {
  if (!(dt >= 0.0f) || dt > 1.0f) throw std::invalid_argument("advance: dt must be in [0, 1] seconds");
  env_->matcher().advance(dt);
#ifdef MMRL_HAS_OBSTACLE_ENV
  if (obstacle_ && dt > 0.0f) {  // obstacles drift in render time as they do per played frame in training
    std::vector<Obstacle> moved = obstacle_->obstacles();
    move_obstacles(moved, obstacle_->config().field.arena, dt);
    obstacle_->set_scene(std::move(moved), goal_);
    update_obstacles();
  }
#endif
}

void Character::trajectory_world(const float* action12, float* out12) const {
  for (int i = 0; i < ActionLayout::kSize; ++i)
    if (!std::isfinite(action12[i])) throw std::invalid_argument("trajectoryWorld: action has NaN/inf");
  action_to_world(matcher(), action12, out12);
}

float Character::speed() const { return db_->root_velocities[matcher().frame()].norm(); }

float Character::goal_distance() const {
  const Vec3 d = goal_ - matcher().root_position();
  return std::sqrt(d.x() * d.x() + d.z() * d.z());
}

Character::Status Character::status() const {
  Status s;
  s.steps = steps_;
  if (plane_) {
    s.success = goal_distance() < plane_->config().success_radius;
    s.timeout = steps_ >= plane_->config().max_steps;
  }
#ifdef MMRL_HAS_OBSTACLE_ENV
  if (obstacle_) {
    s.collision = obstacle_->colliding();
    s.success = !s.collision && goal_distance() < obstacle_->config().success_radius;
    s.timeout = steps_ >= obstacle_->config().max_steps;
  }
#endif
  return s;
}

void Character::set_level(int level) {
  if (level < 0) throw std::invalid_argument("setLevel: level must be >= 0");
#ifdef MMRL_HAS_OBSTACLE_ENV
  if (obstacle_) obstacle_->set_level(level);  // throws outside the curriculum's levels
#endif
  // The plane task has no levels.
}

}  // namespace mmrl
