#include "wasm/character.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "shared/db/features.h"
#include "shared/db/database_pose.h"
#include "shared/env/action_codec.h"
#include "shared/env/steering.h"
#include "shared/pose/skinning.h"
#include "shared/quality/quality_format.h"

namespace mmrl {

Character::Character(std::shared_ptr<const Database> db, std::shared_ptr<const SearchIndex> index,
                     const std::string& mode, uint64_t seed)
    : db_(std::move(db)), index_(std::move(index)), mode_(mode), display_(*db_), meter_(*db_), tracker_(db_->fps) {
  if (mode == "plane") {
    PlaneEnvConfig config;
    config.matcher.full_pose = true;  // the page shows the pose; the trainer uses the fast path
    click_ = ClickTarget(plane_click_rule(config));
    auto env = std::make_unique<PlaneEnv>(*db_, *index_, config);
    plane_ = env.get();
    env_ = std::move(env);
  } else if (mode == "obstacles") {
    ObstacleEnvConfig config;
    config.matcher.full_pose = true;
    auto env = std::make_unique<ObstacleEnv>(*db_, *index_, config);
    obstacle_ = env.get();
    env_ = std::move(env);
  } else {
    throw std::invalid_argument("Character: mode must be 'plane' or 'obstacles', got '" + mode + "'");
  }
  obs_.resize(env_->observation_size());
  reset(seed);
}

void Character::reset(uint64_t seed) {
  std::mt19937_64 rng(seed);
  env_->reset(rng);
  start_episode_state(seed);
  display_.reset();
  display_.update(matcher(), 0.0f);
  start_run();
}

void Character::start_episode_state(uint64_t seed) {
  stepping_ = false;
  step_ = last_ = StepInfo{};
  steps_ = 0;
  last_search_us_ = last_lookahead_us_ = 0.0;
  proposal_rng_.seed(seed ^ 0x9e3779b97f4a7c15ull);
  has_query_ = false;
  obs_fresh_ = false;
  step_obs_.clear();
  step_frame_ = ObstacleEnv::SensorFrame{};
}

void Character::continue_episode(uint64_t seed) { continue_with(seed, nullptr); }

void Character::continue_episode(uint64_t seed, float goal_x, float goal_z) {
  if (!std::isfinite(goal_x) || !std::isfinite(goal_z))
    throw std::invalid_argument("continueEpisodeTo: x and z must be finite");
  const Vec3 goal(goal_x, 0.0f, goal_z);
  continue_with(seed, &goal);
}

// The pose plays on: the matcher and the pose shown (its planted feet) are not reset.
void Character::continue_with(uint64_t seed, const Vec3* goal) {
  if (!obstacle_) throw std::invalid_argument("continueEpisode: only the obstacle task continues from where the character stands");
  if (stepping_) throw std::logic_error("continueEpisode: a step is playing (play its frames first)");
  std::mt19937_64 rng(seed);
  if (goal)
    obstacle_->continue_episode(rng, *goal);
  else
    obstacle_->continue_episode(rng);
  start_episode_state(seed);
  start_run();
}

// A new target (or episode): the click rules act again, the meter and tracker start over.
void Character::start_run() {
  click_.retarget();
  if (plane_) click_.update(*plane_);
  meter_.clear();
  meter_.add(matcher());
  tracker_.begin(goal(), matcher().root_position());
  if (arrived()) tracker_.mark_success();
}

void Character::set_goal(float x, float z) {
  if (!std::isfinite(x) || !std::isfinite(z)) throw std::invalid_argument("setGoal: x and z must be finite");
  const Vec3 goal(x, 0.0f, z);
  if (plane_) plane_->set_goal(goal);
  if (obstacle_) obstacle_->set_goal(goal);
  obs_fresh_ = false;
  start_run();
}

const std::vector<float>& Character::observe() {
  if (plane_)
    click_.observe(*plane_, obs_.data());
  else
    env_->observe(obs_.data());
  obs_fresh_ = true;
  return obs_;
}

void Character::set_policy_controller(bool policy) {
  if (plane_) click_.set_brake_seconds(plane_click_rule(plane_->config(), policy).brake_seconds);
}

void Character::arrival_action(float* out12) const {
  if (!plane_) throw std::invalid_argument("arrivalAction: only the plane task stops at its target");
  click_.arrival_query(*plane_, out12);
}

std::string Character::quality_json() const {
  return "{\"quality\":" + motion_quality_json(meter_.report()) + ",\"arrival\":" + arrival_run_json(tracker_.run()) + "}";
}

Character::ActResult Character::act(const float* action12) {
  if (stepping_) throw std::logic_error("act: the step before is still playing (play its frames first)");
  ActResult r;
  if (obstacle_) {
    // What the policy was fed for this step (observe() since the last frame), else the same observation now.
    if (!obs_fresh_) observe();
    step_obs_ = obs_;
    step_frame_ = obstacle_->sensor_frame();
  }
  float query[feature::kDims];
  SearchResult s;
  if (env_->begin_step(action12, query, step_)) {
    const auto t0 = std::chrono::steady_clock::now();
    s = index_->search(query);
    std::copy(query, query + feature::kDims, last_query_);
    has_query_ = true;
    last_search_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  env_->start_step(s, step_);
  stepping_ = true;
  r.rejected = step_.action_invalid;
  r.frame = env_->matcher().frame();
  r.cost = s.cost;
  return r;
}

bool Character::play_frame() {
  if (!stepping_) throw std::logic_error("playFrame: no step is playing (act first)");
  const bool over = env_->play_frame(step_);
  obs_fresh_ = false;
  display_.update(matcher(), frame_seconds());
  // A run is measured for its first kQualitySeconds (a page left alone must not grow without bound).
  if (tracker_.run().seconds < kQualitySeconds) {
    meter_.add(matcher());
    tracker_.add_frame(matcher().root_position());
  }
  if (!over) return false;
  stepping_ = false;
  last_ = step_;
  ++steps_;
  // The env's success test, at the step's end: from now on the arrival query plays.
  if (plane_) {
    const bool was = click_.reached();
    click_.update(*plane_);
    if (!was && click_.reached()) tracker_.mark_success();
  }
  return true;
}

float Character::frame_seconds() const { return 1.0f / db_->fps; }

int Character::search_proposals(const float* action12, int proposals, float std_unit, float* out12) {
  if (!obstacle_) throw std::invalid_argument("searchProposals: only the obstacle task has a look-ahead");
  ProposalSearchConfig c;
  c.proposals = proposals;
  c.std_unit = std_unit;
  const auto t0 = std::chrono::steady_clock::now();
  const int k = mmrl::search_proposals(*obstacle_, c, action12, proposal_rng_, out12);
  last_lookahead_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return k;
}

void Character::baseline_action(float* out12) const { mmrl::baseline_action(matcher(), goal(), baseline_, out12); }

void Character::steering_action(float vx, float vz, float fx, float fz, float* out12) const {
  mmrl::steering_action(matcher(), Vec2(vx, vz), Vec2(fx, fz), baseline_, out12);
}

const std::vector<float>& Character::skin() {
  skin_.resize(static_cast<size_t>(db_->joints()) * kSkinFloats);
  display_.write_skin(skin_.data());
  return skin_;
}

const float* Character::last_query() const {
  if (!has_query_) throw std::logic_error("inspect: nothing has been searched yet (act first)");
  return last_query_;
}

void Character::trajectory_world(const float* action12, float* out12) const {
  for (int i = 0; i < ActionLayout::kSize; ++i)
    if (!std::isfinite(action12[i])) throw std::invalid_argument("trajectoryWorld: action has NaN/inf");
  action_to_world(matcher(), action12, out12);
}

float Character::speed() const { return db_->root_velocities[matcher().frame()].norm(); }

Vec3 Character::goal() const {
  Vec3 g = Vec3::Zero();
  env_->target(g);
  return g;
}

float Character::goal_distance() const {
  const Vec3 d = goal() - matcher().root_position();
  return std::sqrt(d.x() * d.x() + d.z() * d.z());
}

const std::vector<float>& Character::obstacles() {
  obstacles_.clear();
  if (obstacle_)
    for (const Obstacle& o : obstacle_->obstacles()) {
      obstacles_.push_back(o.position.x());
      obstacles_.push_back(o.position.y());
      obstacles_.push_back(o.radius);
    }
  return obstacles_;
}

void Character::set_level(int level) {
  if (level < 0) throw std::invalid_argument("setLevel: level must be >= 0");
  if (obstacle_) obstacle_->set_level(level);  // throws outside the curriculum's levels; the plane task has none
}

}  // namespace mmrl
