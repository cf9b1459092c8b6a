// The obstacle task: reset with obstacles, observation with the sensor, frame-by-frame step
// with collision checks, and the hit reward.
#include "shared/env/obstacle_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/db/features.h"
#include "shared/env/action_codec.h"
#include "shared/env/goal_task.h"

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
  ObservationLayout l;
  l.slices.push_back({"character", 0, feature::kCharacterDims,
                      "c: normalized feature dims 0..14 of the frame playing: left foot position, right foot "
                      "position, left foot velocity, right foot velocity, hip velocity (x,y,z each, root frame)"});
  l.slices.push_back({"goal", feature::kCharacterDims, 2, "g: goal (x, z) in the root frame, metres * goal_obs_scale"});
  std::string sensor_text =
      "o: occupancy grid in the root frame, sensor[row * cells + col] = fraction of the cell inside "
      "obstacles; cell centre x = (col - (cells-1)/2) * cell_size (left), z = (row - (cells-1)/2) * "
      "cell_size + forward_offset (forward)";
  if (c.sensor.velocity)  // the occupancy-only layout stays byte-identical (shipped policies compare it)
    sensor_text += "; with sensor_velocity two more planes follow, sensor[n + i], sensor[2n + i] (n = cells^2): "
                   "occupancy-weighted obstacle velocity in the root frame, x (left) and z (forward), m/s * "
                   "sensor_velocity_scale";
  if (!c.sensor.lookahead.empty())
    sensor_text += "; then one occupancy plane per sensor_lookahead_j (seconds): the same grid, in the root frame "
                   "now, over the obstacles moved on by their velocity for that time (bouncing off the walls)";
  if (c.sensor.nearest > 0)
    sensor_text += "; then the sensor_nearest discs closest to the character by edge distance, nearest first, "
                   "5 values each: centre x (left), z (forward) in the root frame (m), velocity x, z in the root "
                   "frame (m/s), radius (m); missing discs all zeros";
  l.slices.push_back({"sensor", feature::kCharacterDims + 2, c.sensor.size(), sensor_text});
  l.params.push_back({"goal_obs_scale", c.goal_obs_scale});
  l.params.push_back({"step_seconds", c.step_seconds});
  l.params.push_back({"success_radius", c.success_radius});
  l.params.push_back({"max_steps", c.max_steps});
  l.params.push_back({"sensor_cells", c.sensor.cells});
  l.params.push_back({"sensor_cell_size", c.sensor.cell_size});
  l.params.push_back({"sensor_forward_offset", c.sensor.forward_offset});
  l.params.push_back({"sensor_subsamples", c.sensor.subsamples});
  for (size_t j = 0; j < c.sensor.lookahead.size(); ++j)
    l.params.push_back({"sensor_lookahead_" + std::to_string(j), c.sensor.lookahead[j]});
  if (c.sensor.nearest > 0) l.params.push_back({"sensor_nearest", c.sensor.nearest});
  if (c.sensor.velocity) {
    l.params.push_back({"sensor_velocity", 1});
    l.params.push_back({"sensor_velocity_scale", c.sensor.velocity_scale});
  }
  l.params.push_back({"character_radius", c.character_radius});
  l.params.push_back({"obstacle_count", c.field.count});
  l.params.push_back({"arena", c.field.arena});
  return l;
}

MatcherConfig env_matcher_config(const ObstacleEnvConfig& c) {
  MatcherConfig m = c.matcher;
  m.search_interval = 0.0f;  // one search per RL step, done by the env
  return m;
}

}  // namespace

void validate(const ObstacleEnvConfig& c) { checked(c); }

ObstacleEnv::ObstacleEnv(const Database& db, const SearchIndex& index, ObstacleEnvConfig config)
    : db_(&db), index_(&index), config_(checked(config)), matcher_(db, index, env_matcher_config(config_)),
      layout_(obstacle_layout(config_)) {
  if (db.frames <= 0) throw std::invalid_argument("ObstacleEnv: the database has no frames");
  if (db.feature_min.size() != static_cast<size_t>(feature::kDims))
    throw std::invalid_argument("ObstacleEnv: the database has no feature_min/max (needed to clamp actions)");
  config_.matcher = matcher_.config();
  start_frames_ = searchable_start_frames(db, "ObstacleEnv");
  rebuild_hash();
}

void ObstacleEnv::set_level(int level) {
  curriculum_level(level);  // range check
  config_.level = level;
}

ObstacleEnv::ObstacleEnv(const ObstacleEnv& o)
    : Env(o), db_(o.db_), index_(o.index_), config_(o.config_), matcher_(o.matcher_), layout_(o.layout_),
      start_frames_(o.start_frames_), obstacles_(o.obstacles_), predicted_planes_(o.predicted_planes_),
      goal_(o.goal_), t_(o.t_), pending_hits_(o.pending_hits_) {
  rebuild_hash();
}

void ObstacleEnv::rebuild_hash() {
  hash_.build(obstacles_, config_.field.arena, config_.hash_cell);
  const std::vector<float>& times = config_.sensor.lookahead;
  if (!predicted_planes_) return;
  future_.resize(times.size());
  future_hash_.resize(times.size());
  for (size_t j = 0; j < times.size(); ++j) {
    future_[j] = obstacles_;
    move_obstacles(future_[j], config_.field.arena, times[j]);
    future_hash_[j].build(future_[j], config_.field.arena, config_.hash_cell);
  }
}

void ObstacleEnv::reset(std::mt19937_64& g) {
  const CurriculumLevel lv = curriculum_level(config_.level);
  reset_at_origin(matcher_, start_frames_, g);
  goal_ = sample_goal(lv.goal_area, config_.goal_min_distance, g);
  obstacles_ = spawn_obstacles(config_.field, lv.speed_factor, Vec2::Zero(), ground(goal_), g);
  rebuild_hash();
  t_ = 0;
}

void ObstacleEnv::set_scene(std::vector<Obstacle> obstacles, const Vec3& world_goal) {
  const float lim = 0.5f * config_.field.arena;
  for (const Obstacle& o : obstacles)
    if (!(o.radius > 0.0f) || !(std::abs(o.position.x()) <= lim - o.radius) ||
        !(std::abs(o.position.y()) <= lim - o.radius) || !o.velocity.allFinite())
      throw std::invalid_argument("ObstacleEnv::set_scene: every obstacle must be a finite disc inside the arena");
  obstacles_ = std::move(obstacles);
  goal_ = world_goal;
  rebuild_hash();
}

Vec2 ObstacleEnv::goal_local() const { return goal_in_root_frame(matcher_, goal_); }

bool ObstacleEnv::colliding() const {
  return disc_overlaps_any(obstacles_, ground(matcher_.root_position()), config_.character_radius);
}

int ObstacleEnv::count_hits(const float* action12) const {
  float t[ActionLayout::kSize], world[ActionLayout::kSize];
  if (!sanitize_action(*db_, action12, t)) return 0;
  action_to_world(matcher_, t, world);
  const Vec2 points[3] = {Vec2(world[0], world[1]), Vec2(world[2], world[3]), Vec2(world[4], world[5])};
  if (!config_.predict_hits) return hash_.count_points_inside(points, 3);
  int hits = 0;
  for (int k = 0; k < 3; ++k) {
    const float ahead = static_cast<float>(feature::kTrajectoryOffsets[k]) / db_->fps;
    for (const Obstacle& o : obstacles_)
      if ((o.position + o.velocity * ahead - points[k]).squaredNorm() < o.radius * o.radius) {
        ++hits;
        break;
      }
  }
  return hits;
}

void ObstacleEnv::drop_predicted_planes() {
  predicted_planes_ = false;
  future_.clear();
  future_hash_.clear();
}

void ObstacleEnv::sense(float* out) const {
  if (!predicted_planes_ && !config_.sensor.lookahead.empty())
    throw std::logic_error("ObstacleEnv: observed after drop_predicted_planes");
  const Vec3 f = matcher_.root_rotation() * Vec3(0.0f, 0.0f, 1.0f);
  const Vec3 l = matcher_.root_rotation() * Vec3(1.0f, 0.0f, 0.0f);
  const Vec2 root = ground(matcher_.root_position()), forward = Vec2(f.x(), f.z()).normalized(),
             left = Vec2(l.x(), l.z()).normalized();
  sense_obstacles(config_.sensor, hash_, root, forward, left, out, scratch_);
  // Predicted planes: occupancy only, same grid (in the root frame now) over the moved obstacles.
  const int n = config_.sensor.cells * config_.sensor.cells;
  float* plane = out + n * config_.sensor.now_planes();
  for (size_t j = 0; j < future_hash_.size(); ++j, plane += n)
    sense_occupancy(config_.sensor, future_hash_[j], root, forward, left, plane, scratch_);
  if (config_.sensor.nearest > 0)
    sense_nearest(config_.sensor, obstacles_, root, forward, left, out + config_.sensor.grid_size(), scratch_);
}

void ObstacleEnv::observe(float* obs) const {
  const float* c = matcher_.current_feature();
  for (int i = 0; i < feature::kCharacterDims; ++i) obs[i] = c[feature::kCharacterBegin + i];
  const Vec2 g = goal_local() * config_.goal_obs_scale;
  obs[feature::kCharacterDims] = g.x();
  obs[feature::kCharacterDims + 1] = g.y();
  sense(obs + feature::kCharacterDims + 2);
}

bool ObstacleEnv::begin_step(const float* action, float* query27, StepInfo& info) {
  float t[ActionLayout::kSize];
  if (!begin_matching_step(*db_, matcher_, action, t, query27, info)) {
    pending_hits_ = 0;
    return false;
  }
  std::copy(query27, query27 + feature::kDims, query_);
  // Hits are judged where the action is given: the obstacles as the policy sensed them.
  pending_hits_ = count_hits(t);
  return true;
}

void ObstacleEnv::end_step(const SearchResult& result, StepInfo& info) {
  apply_search_result(*db_, matcher_, result, query_, info, "ObstacleEnv");
  info.hits = info.action_invalid ? 0 : pending_hits_;
  // Frame by frame, so a collision in the middle of the step is not missed.
  const int frames = std::max(1, static_cast<int>(std::lround(config_.step_seconds * db_->fps)));
  const float dt = config_.step_seconds / frames;
  for (int k = 0; k < frames && !info.collision; ++k) {
    move_obstacles(obstacles_, config_.field.arena, dt);
    matcher_.advance(dt);
    info.collision = colliding();
  }
  rebuild_hash();
  ++t_;
  const float d = goal_local().norm();
  if (!info.action_invalid)
    info.reward = std::exp(-d) + (config_.hit_reward ? std::exp(-static_cast<float>(info.hits)) : 0.0f);
  if (info.collision)
    info.done = true;
  else
    finish_goal_step(d, t_, config_.success_radius, config_.success_bonus, config_.max_steps, info);
}

}  // namespace mmrl
