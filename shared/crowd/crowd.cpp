#include "shared/crowd/crowd.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/anim/rng.h"
#include "shared/db/features.h"
#include "shared/env/baseline.h"
#include "shared/pose/skinning.h"

namespace mmrl {
namespace {

float fastest_root(const Database& db) {
  float v = 0.0f;
  for (const Vec3& r : db.root_velocities) v = std::max(v, std::hypot(r.x(), r.z()));
  return v;
}

CrowdConfig checked(CrowdConfig c, int members) {
  if (members < 1 || members > 100000) throw std::invalid_argument("Crowd: members must be in 1..100000");
  if (!(c.member_radius > 0.0f) || !(c.goal_horizon > 0.0f) || !(c.success_radius > 0.0f) || !(c.spacing > 0.0f) ||
      !(c.goal_min >= 0.0f) || !(c.goal_max >= c.goal_min))
    throw std::invalid_argument("CrowdConfig: radius, horizon, success radius and spacing > 0, 0 <= goal_min <= goal_max");
  c.task.matcher.full_pose = c.full_pose;
  validate(c.task);
  return c;
}

}  // namespace

Crowd::Crowd(const Database& db, const SearchIndex& index, int members, uint64_t seed, CrowdConfig config)
    : db_(&db), index_(&index), config_(checked(config, members)), layout_(obstacle_observation_layout(config_.task)),
      rng_(seed) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(members))));
  half_ = 0.5f * side * config_.spacing;
  const float max_speed = fastest_root(db);
  const std::vector<int> starts = searchable_start_frames(db, "Crowd");
  const int per_step = StepFrames(config_.task.step_seconds, db.fps).per_step();
  constexpr float kPi = 3.14159265358979f;
  for (int i = 0; i < members; ++i) {
    members_.push_back(std::make_unique<CrowdMember>(db, index, config_, field_, i, max_speed));
    if (config_.full_pose) displays_.emplace_back(db);
    // A jittered grid, a random heading and start frame; one draw per statement (portable order).
    const float jx = rng::uniform(rng_, -0.25f, 0.25f), jz = rng::uniform(rng_, -0.25f, 0.25f);
    const float x = ((i % side) - 0.5f * (side - 1) + jx) * config_.spacing;
    const float z = ((i / side) - 0.5f * (side - 1) + jz) * config_.spacing;
    const int frame = starts[rng::index(rng_, static_cast<int>(starts.size()))];
    const float yaw = rng::uniform(rng_, -kPi, kPi);
    const Vec3 at(x, 0.0f, z);
    members_.back()->place(frame, at, yaw, draw_goal(at));
    hold_.push_back(i % per_step);
  }
  for (DisplayPose& d : displays_) d.set_foot_lock(config_.foot_lock);
  info_.assign(members, StepInfo{});
  searches_.assign(members, MemberSearch{});
  stepping_.assign(members, 0);
  goal_time_.assign(members, 0.0);
  colliding_.assign(members, 0);
  roots_.assign(static_cast<size_t>(members) * 4, 0.0f);
  if (config_.full_pose) skin_.assign(static_cast<size_t>(members) * db.joints() * kSkinFloats, 0.0f);
  refresh();
  previous_pairs_ = pairs_;  // members that start touching are no collision
}

Vec3 Crowd::draw_goal(const Vec3& from) {
  constexpr float kPi = 3.14159265358979f;
  const float angle = rng::uniform(rng_, -kPi, kPi);
  const float d = rng::uniform(rng_, config_.goal_min, config_.goal_max);
  // Inside the crowd's square: a goal that would leave it is mirrored back in.
  auto fold = [&](float v) { return v > half_ ? 2.0f * half_ - v : v < -half_ ? -2.0f * half_ - v : v; };
  const float x = std::clamp(fold(from.x() + std::sin(angle) * d), -half_, half_);
  const float z = std::clamp(fold(from.z() + std::cos(angle) * d), -half_, half_);
  return Vec3(x, 0.0f, z);
}

void Crowd::observe_idle(float* out) const {
  const int n = observation_size();
  for (size_t k = 0; k < idle_.size(); ++k) members_[idle_[k]]->observe(out + k * n);
}

void Crowd::baseline_idle(float* out) const {
  const BaselineConfig springs;
  for (size_t k = 0; k < idle_.size(); ++k) {
    const CrowdMember& m = *members_[idle_[k]];
    baseline_action(m.matcher(), m.goal(), springs, out + 12 * k);
  }
}

void Crowd::act_idle(const float* actions) {
  std::vector<float> queries;
  std::vector<int> searched;
  float query[feature::kDims];
  for (size_t k = 0; k < idle_.size(); ++k) {
    const int i = idle_[k];
    info_[i] = StepInfo{};
    if (members_[i]->begin_step(actions + 12 * k, query, info_[i])) {
      queries.insert(queries.end(), query, query + feature::kDims);
      searched.push_back(i);
    }
  }
  std::vector<SearchResult> results(searched.size());
  if (!searched.empty()) index_->search_batch(queries.data(), static_cast<int>(searched.size()), results.data());
  size_t r = 0;
  for (int i : idle_) {
    const bool valid = r < searched.size() && searched[r] == i;
    MemberSearch& last = searches_[i];
    if (valid) {
      std::copy_n(&queries[r * feature::kDims], feature::kDims, last.query.begin());
      last.searched = true;
    }
    members_[i]->start_step(valid ? results[r++] : SearchResult{}, info_[i]);
    last.frame = members_[i]->matcher().frame();
    last.rejected = !valid;
    ++last.steps;
    stepping_[i] = 1;
    ++stats_.steps;
  }
  idle_.clear();
}

void Crowd::play_frame() {
  if (!idle_.empty()) throw std::logic_error("Crowd::play_frame: members are waiting for actions (act_idle first)");
  const float dt = frame_seconds();
  stats_.seconds += dt;
  for (int i = 0; i < size(); ++i) {
    CrowdMember& m = *members_[i];
    if (hold_[i] > 0) {  // the stagger: plays on before its first step
      --hold_[i];
      m.matcher().advance(dt);
    } else if (m.play_frame(info_[i])) {
      stepping_[i] = 0;
      if (info_[i].success) {
        ++stats_.arrivals;
        time_sum_ += stats_.seconds - goal_time_[i];
        stats_.time_to_target = time_sum_ / stats_.arrivals;
        m.set_goal(draw_goal(m.matcher().root_position()));
        goal_time_[i] = stats_.seconds;
      }
    }
    if (config_.full_pose) displays_[i].update(m.matcher(), dt);
  }
  refresh();
}

void Crowd::refresh() {
  const int n = size();
  discs_.resize(n);
  for (int i = 0; i < n; ++i) {
    const CrowdMember& m = *members_[i];
    const Vec3 p = m.matcher().root_position();
    discs_[i].position = Vec2(p.x(), p.z());
    discs_[i].velocity = m.velocity();
    discs_[i].radius = config_.member_radius;
    float* root = &roots_[4 * i];
    root[0] = p.x(), root[1] = p.z(), root[2] = m.matcher().root_yaw(), root[3] = discs_[i].velocity.norm();
  }
  field_.build(discs_, 2.0f);
  // Collisions: pairs closer than two radii, counted when they start.
  pairs_.clear();
  std::fill(colliding_.begin(), colliding_.end(), 0);
  for (int i = 0; i < n; ++i) {
    field_.near(discs_[i].position, 2.0f * config_.member_radius, i, near_);
    for (int k : near_) {
      colliding_[i] = 1;
      if (k > i) pairs_.push_back(static_cast<uint64_t>(i) << 32 | static_cast<uint32_t>(k));
    }
  }
  for (uint64_t p : pairs_)
    if (!std::binary_search(previous_pairs_.begin(), previous_pairs_.end(), p)) ++stats_.collisions;
  stats_.colliding_pairs = static_cast<int>(pairs_.size());
  std::swap(previous_pairs_, pairs_);  // pairs_ is built ascending (i, then k ascending)
  idle_.clear();
  for (int i = 0; i < n; ++i)
    if (!stepping_[i] && hold_[i] == 0) idle_.push_back(i);
  if (config_.full_pose) {
    const size_t per = static_cast<size_t>(db_->joints()) * kSkinFloats;
    for (int i = 0; i < n; ++i) displays_[i].write_skin(&skin_[per * i]);
  }
}

void Crowd::set_goal(int member, float x, float z) {
  if (!std::isfinite(x) || !std::isfinite(z)) throw std::invalid_argument("Crowd::set_goal: x and z must be finite");
  members_.at(member)->set_goal(Vec3(x, 0.0f, z));
  goal_time_[member] = stats_.seconds;
}

void Crowd::set_avoidance(bool on) {
  config_.avoidance = on;
  for (auto& m : members_) m->set_avoidance(on);
}

void Crowd::set_foot_lock(bool on) {
  config_.foot_lock = on;
  for (DisplayPose& d : displays_) d.set_foot_lock(on);
}

void Crowd::clear_stats() {
  stats_ = CrowdStats{};
  time_sum_ = 0;
  std::fill(goal_time_.begin(), goal_time_.end(), 0.0);
}

}  // namespace mmrl
