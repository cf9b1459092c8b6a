// The obstacle task: reset with obstacles, observation with the sensor, frame-by-frame step
// with collision checks, and the hit reward.
#include "shared/env/obstacle_env.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/db/features.h"
#include "shared/env/action_codec.h"

namespace mmrl {
namespace {

Vec2 ground(const Vec3& v) { return Vec2(v.x(), v.z()); }

const ObstacleEnvConfig& checked(const ObstacleEnvConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("ObstacleEnvConfig: " + what); };
  if (!(c.step_seconds > 0.0f) || !std::isfinite(c.step_seconds)) fail("step_seconds must be > 0");
  if (!(c.goal_min_distance >= 0.0f) || !(c.goal_min_distance < 0.5f * curriculum_level(0).goal_area))
    fail("goal_min_distance must be in [0, 2.5) (half the smallest goal area)");
  if (!(c.success_radius >= 0.0f)) fail("success_radius must be >= 0");
  if (!std::isfinite(c.success_bonus)) fail("success_bonus must be finite");
  if (c.max_steps <= 0) fail("max_steps must be > 0");
  if (!(c.goal_obs_scale > 0.0f) || !std::isfinite(c.goal_obs_scale)) fail("goal_obs_scale must be > 0");
  if (!(c.character_radius >= 0.0f) || !std::isfinite(c.character_radius)) fail("character_radius must be >= 0");
  if (!(c.hash_cell > 0.0f) || !std::isfinite(c.hash_cell)) fail("hash_cell must be > 0");
  curriculum_level(c.level);
  validate(c.field);
  validate(c.sensor);
  if (!(curriculum_level(kCurriculumMaxLevel).goal_area <= c.field.arena))
    fail("the arena must hold the largest goal area (10 m)");
  return c;
}

ObservationLayout obstacle_layout(const ObstacleEnvConfig& c) {
  ObservationLayout l = goal_task_layout(c.goal_obs_scale, c.step_seconds, c.success_radius, c.max_steps);
  std::string sensor_text =
      "o: occupancy grid in the root frame, sensor[row * cells + col] = fraction of the cell inside "
      "obstacles; cell centre x = (col - (cells-1)/2) * cell_size (left), z = (row - (cells-1)/2) * "
      "cell_size + forward_offset (forward)";
  if (!c.sensor.lookahead.empty())
    sensor_text += "; then one occupancy plane per sensor_lookahead_j (seconds): the same grid, in the root frame "
                   "now, over the obstacles moved on by their velocity for that time (bouncing off the walls)";
  l.slices.push_back({"sensor", feature::kCharacterDims + 2, c.sensor.size(), sensor_text});
  l.params.push_back({"sensor_cells", c.sensor.cells});
  l.params.push_back({"sensor_cell_size", c.sensor.cell_size});
  l.params.push_back({"sensor_forward_offset", c.sensor.forward_offset});
  l.params.push_back({"sensor_subsamples", c.sensor.subsamples});
  for (size_t j = 0; j < c.sensor.lookahead.size(); ++j)
    l.params.push_back({"sensor_lookahead_" + std::to_string(j), c.sensor.lookahead[j]});
  l.params.push_back({"character_radius", c.character_radius});
  l.params.push_back({"obstacle_count", c.field.count});
  l.params.push_back({"arena", c.field.arena});
  return l;
}

}  // namespace

void validate(const ObstacleEnvConfig& c) { checked(c); }
ObservationLayout obstacle_observation_layout(const ObstacleEnvConfig& c) { return obstacle_layout(checked(c)); }

ObstacleEnv::ObstacleEnv(const Database& db, const SearchIndex& index, ObstacleEnvConfig config)
    : GoalTask(db, index, checked(config).matcher, config.step_seconds, "ObstacleEnv", config.terms), config_(config) {
  config_.matcher = matcher_.config();
  layout_ = obstacle_layout(config_);
  rebuild_hash();
}

void ObstacleEnv::set_level(int level) {
  curriculum_level(level);  // range check
  config_.level = level;
}

ObstacleEnv::ObstacleEnv(const ObstacleEnv& o)
    : GoalTask(o), config_(o.config_), centre_(o.centre_), obstacles_(o.obstacles_), predicted_planes_(o.predicted_planes_),
      pending_hits_(o.pending_hits_) {
  rebuild_hash();
}

void ObstacleEnv::rebuild_hash() {
  hash_.build(obstacles_, config_.field.arena, config_.hash_cell, centre_);
  const std::vector<float>& times = config_.sensor.lookahead;
  if (!predicted_planes_) return;
  future_.resize(times.size());
  future_hash_.resize(times.size());
  for (size_t j = 0; j < times.size(); ++j) {
    future_[j] = obstacles_;
    move_obstacles(future_[j], config_.field.arena, times[j], centre_);
    future_hash_[j].build(future_[j], config_.field.arena, config_.hash_cell, centre_);
  }
}

void ObstacleEnv::reset(std::mt19937_64& g) {
  const CurriculumLevel lv = curriculum_level(config_.level);
  start_episode(g, lv.goal_area, config_.goal_min_distance);
  centre_ = Vec2::Zero();
  obstacles_ = spawn_obstacles(config_.field, lv.speed_factor, centre_, ground(goal_), g);
  rebuild_hash();
}

void ObstacleEnv::continue_episode(std::mt19937_64& g) {
  const CurriculumLevel lv = curriculum_level(config_.level);
  // sample_goal's square is centred on the origin: around the root it is where reset would put it.
  continue_episode(g, matcher_.root_position() + sample_goal(lv.goal_area, config_.goal_min_distance, g));
}

void ObstacleEnv::continue_episode(std::mt19937_64& g, const Vec3& world_goal) {
  const CurriculumLevel lv = curriculum_level(config_.level);
  start_episode_here(world_goal);
  centre_ = ground(matcher_.root_position());
  // The start clearance keeps the character out of every disc, as at reset.
  obstacles_ = spawn_obstacles(config_.field, lv.speed_factor, centre_, ground(goal_), g);
  rebuild_hash();
}

void ObstacleEnv::set_scene(std::vector<Obstacle> obstacles, const Vec3& world_goal) {
  const float lim = 0.5f * config_.field.arena;
  for (const Obstacle& o : obstacles)
    if (!(o.radius > 0.0f) || !(std::abs(o.position.x() - centre_.x()) <= lim - o.radius) ||
        !(std::abs(o.position.y() - centre_.y()) <= lim - o.radius) || !o.velocity.allFinite())
      throw std::invalid_argument("ObstacleEnv::set_scene: every obstacle must be a finite disc inside the arena");
  obstacles_ = std::move(obstacles);
  goal_ = world_goal;
  rebuild_hash();
}

bool ObstacleEnv::colliding() const {
  return disc_overlaps_any(obstacles_, ground(matcher_.root_position()), config_.character_radius);
}

int ObstacleEnv::count_hits(const float* action12) const {
  float t[ActionLayout::kSize], world[ActionLayout::kSize];
  if (!sanitize_action(*db_, action12, t)) return 0;
  action_to_world(matcher_, t, world);
  const Vec2 points[3] = {Vec2(world[0], world[1]), Vec2(world[2], world[3]), Vec2(world[4], world[5])};
  return hash_.count_points_inside(points, 3);
}

void ObstacleEnv::drop_predicted_planes() {
  predicted_planes_ = false;
  future_.clear();
  future_hash_.clear();
}

ObstacleEnv::SensorFrame ObstacleEnv::sensor_frame() const {
  const Vec3 f = matcher_.root_rotation() * Vec3(0.0f, 0.0f, 1.0f);
  const Vec3 l = matcher_.root_rotation() * Vec3(1.0f, 0.0f, 0.0f);
  SensorFrame s;
  s.root = ground(matcher_.root_position());
  s.forward = Vec2(f.x(), f.z()).normalized();
  s.left = Vec2(l.x(), l.z()).normalized();
  return s;
}

void ObstacleEnv::sense(float* out) const {
  if (!predicted_planes_ && !config_.sensor.lookahead.empty())
    throw std::logic_error("ObstacleEnv: observed after drop_predicted_planes");
  const SensorFrame s = sensor_frame();
  // Now, then the predicted planes: the same grid (in the root frame now) over the moved obstacles.
  const int n = config_.sensor.cells * config_.sensor.cells;
  sense_occupancy(config_.sensor, hash_, s.root, s.forward, s.left, out, scratch_);
  float* plane = out + n;
  for (size_t j = 0; j < future_hash_.size(); ++j, plane += n)
    sense_occupancy(config_.sensor, future_hash_[j], s.root, s.forward, s.left, plane, scratch_);
}

void ObstacleEnv::observe(float* obs) const {
  observe_character_and_goal(obs, config_.goal_obs_scale);
  sense(obs + feature::kCharacterDims + 2);
}

bool ObstacleEnv::begin_step(const float* action, float* query27, StepInfo& info) {
  // Hits are judged where the action is given: the obstacles as the policy sensed them.
  const bool valid = GoalTask::begin_step(action, query27, info);
  pending_hits_ = valid ? count_hits(action_) : 0;
  return valid;
}

void ObstacleEnv::start_step(const SearchResult& result, StepInfo& info) {
  GoalTask::start_step(result, info);
  info.hits = info.action_invalid ? 0 : pending_hits_;
}

// Frame by frame, so a collision in the middle of the step is not missed.
bool ObstacleEnv::play_frame(StepInfo& info) {
  const float dt = frames_.next();
  move_obstacles(obstacles_, config_.field.arena, dt, centre_);
  matcher_.advance(dt);
  frame_played();
  info.collision = colliding();
  if (!frames_.done() && !info.collision) return false;
  rebuild_hash();
  if (!info.action_invalid && config_.hit_reward) info.reward += std::exp(-static_cast<float>(info.hits));
  finish_step(config_.success_radius, config_.success_bonus, config_.max_steps, info);
  return true;
}

}  // namespace mmrl
