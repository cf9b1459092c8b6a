#include "shared/matcher/matcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/anim/kinematics.h"
#include "shared/db/rest.h"
#include "shared/matcher/clip_range.h"
#include "shared/matcher/spring.h"

namespace mmrl {
namespace {

constexpr int kAdjacentFrames = 3;     // a best frame this close ahead/behind in the same clip: keep playing
constexpr float kFrameEps = 1e-4f;     // frames: absorbs float rounding of dt * fps

void check_size(size_t got, size_t want, const char* what) {
  if (got != want)
    throw std::invalid_argument(std::string("Matcher: database ") + what + " has " + std::to_string(got) +
                                " entries, expected " + std::to_string(want));
}

// Finite-difference velocities of the database pose at frame f (forward, backward at a clip end).
struct FramePair {
  int a, b;
};
FramePair difference_frames(const Database& db, int f) {
  FrameRange r = clip_range_of(db, f);
  if (f + 1 < r.stop) return {f, f + 1};
  if (f - 1 >= r.start) return {f - 1, f};
  return {f, f};
}

}  // namespace

bool Matcher::keepable(int f) const {
  if (db_->searchable[f]) return true;
  if (db_->range_starts.empty()) return false;  // no clips: no take to end at rest
  return f + 1 < clip_range_of(*db_, f).stop && clip_ends_at_rest(*db_, db_->clip_of(f));
}

Matcher::Matcher(const Database& db, const SearchIndex& index, MatcherConfig config)
    : db_(&db), index_(&index), config_(config) {
  if (db.frames <= 0) throw std::invalid_argument("Matcher: empty database");
  if (!(db.fps > 0.0f)) throw std::invalid_argument("Matcher: database fps must be positive");
  if (!index.database() || index.database()->frames != db.frames)
    throw std::invalid_argument("Matcher: search index was not built on this database");
  if (!(config.search_interval >= 0.0f) || !(config.inertialize_halflife > 0.0f))
    throw std::invalid_argument("Matcher: search_interval must be >= 0 and inertialize_halflife > 0");
  const size_t n = static_cast<size_t>(db.frames);
  check_size(db.features.size(), n * feature::kDims, "features");
  check_size(db.searchable.size(), n, "searchable");
  check_size(db.root_velocities.size(), n, "root_velocities");
  check_size(db.root_angular_velocities.size(), n, "root_angular_velocities");
  check_size(db.range_stops.size(), db.range_starts.size(), "range_stops");
  if (config.full_pose) {
    const int J = db.joints();
    if (J < 2 || static_cast<int>(db.skeleton.parents.size()) != J || static_cast<int>(db.skeleton.offsets.size()) != J)
      throw std::invalid_argument("Matcher: full pose needs a skeleton with root and hips (joints >= 2)");
    check_size(db.rotations.size(), n * J, "rotations");
    check_size(db.hip_positions.size(), n, "hip_positions");
    offset_positions_.assign(J, Vec3::Zero());
    offset_velocities_.assign(J, Vec3::Zero());
    offset_rotations_.assign(J, Vec3::Zero());
    offset_angular_velocities_.assign(J, Vec3::Zero());
    local_positions_.assign(J, Vec3::Zero());
    local_rotations_.assign(J, Quat::Identity());
    world_positions_.assign(J, Vec3::Zero());
    world_rotations_.assign(J, Quat::Identity());
  }
  trajectory_.assign(feature::kTrajectoryDims, 0.0f);
  reset(0, Vec3::Zero(), 0.0f);
}

void Matcher::reset(int frame, const Vec3& position, float yaw) {
  if (frame < 0 || frame >= db_->frames)
    throw std::out_of_range("Matcher::reset: frame " + std::to_string(frame) + " outside [0, " +
                            std::to_string(db_->frames) + ")");
  if (!position.allFinite() || !std::isfinite(yaw)) throw std::invalid_argument("Matcher::reset: non-finite root");
  frame_ = frame;
  frame_fraction_ = 0.0f;
  search_timer_ = 0.0f;
  root_position_ = position;
  root_rotation_ = quat_from_heading(yaw);
  has_trajectory_ = false;
  searches_ = transitions_ = 0;
  search_seconds_ = 0.0;
  for (auto* v : {&offset_positions_, &offset_velocities_, &offset_rotations_, &offset_angular_velocities_})
    std::fill(v->begin(), v->end(), Vec3::Zero());
  if (config_.full_pose) update_pose();
}

float Matcher::root_yaw() const { return heading_of(root_rotation_); }

void Matcher::build_query(const float* trajectory12, float* query27) const {
  const float* c = db_->feature(frame_);
  for (int d = 0; d < feature::kCharacterDims; ++d) query27[feature::kCharacterBegin + d] = c[feature::kCharacterBegin + d];
  for (int d = 0; d < feature::kTrajectoryDims; ++d) query27[feature::kTrajectoryBegin + d] = trajectory12[d];
}

void Matcher::set_trajectory(const float* trajectory12) {
  for (int d = 0; d < feature::kTrajectoryDims; ++d) {
    if (!std::isfinite(trajectory12[d]))
      throw std::invalid_argument("Matcher::set_trajectory: dimension " + std::to_string(d) + " is not finite");
    trajectory_[d] = trajectory12[d];
  }
  has_trajectory_ = true;
}

SearchResult Matcher::search_and_transition(const float* trajectory12) { return search_with(trajectory12); }

SearchResult Matcher::search_with(const float* trajectory12) {
  float q[feature::kDims];
  build_query(trajectory12, q);
  auto t0 = std::chrono::steady_clock::now();
  // The frame playing is the candidate to beat (by the bias), if it may be kept (keepable).
  SearchResult current;
  float current_cost = std::numeric_limits<float>::infinity();
  if (keepable(frame_)) {
    current_cost = feature_cost(db_->feature(frame_), q);
    current = {frame_, current_cost - config_.transition_cost_bias};
  }
  SearchResult best = index_->search(q, current, rewind_exclusion());
  search_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++searches_;
  search_timer_ = 0.0f;
  if (best.frame == frame_) best.cost = current_cost;
  return finish_search(best);
}

SearchResult Matcher::take_search_result(SearchResult best, const float* query27) {
  if (best.frame >= 0 && rewind_exclusion().contains(best.frame)) best = search_excluding_rewinds(query27);
  if (keepable(frame_)) {
    const float current_cost = feature_cost(db_->feature(frame_), query27);
    if (!(best.cost < current_cost - config_.transition_cost_bias)) best = {frame_, current_cost};
  }
  return finish_search(best);
}

SearchResult Matcher::finish_search(const SearchResult& best) {
  if (best.frame < 0 || best.frame == frame_) return best;
  const FrameRange r = clip_range_of(*db_, frame_);
  const bool adjacent = keepable(frame_) && best.frame >= r.start && best.frame < r.stop &&
                        std::abs(best.frame - frame_) <= kAdjacentFrames;
  if (!adjacent) transition_to(best.frame);
  return best;
}

FrameExclusion Matcher::rewind_exclusion() const {
  const FrameRange r = clip_range_of(*db_, frame_);
  return {std::max(r.start, frame_ - kRewindFrames), frame_};
}

SearchResult Matcher::search_excluding_rewinds(const float* query27) const {
  return index_->search(query27, SearchResult{}, rewind_exclusion());
}

void Matcher::transition_to(int frame) {
  if (frame < 0 || frame >= db_->frames)
    throw std::out_of_range("Matcher::transition_to: frame " + std::to_string(frame) + " outside [0, " +
                            std::to_string(db_->frames) + ")");
  if (frame == frame_) return;
  if (config_.full_pose) inertialize_to(frame);
  frame_ = frame;
  ++transitions_;
  if (config_.full_pose) update_pose();
}

void Matcher::inertialize_to(int dst) {
  const Database& db = *db_;
  const float fps = db.fps;
  const FramePair s = difference_frames(db, frame_), d = difference_frames(db, dst);
  // Hips translation (local to the root).
  inertialize_transition(offset_positions_[1], offset_velocities_[1], db.hip_positions[frame_],
                         (db.hip_positions[s.b] - db.hip_positions[s.a]) * fps, db.hip_positions[dst],
                         (db.hip_positions[d.b] - db.hip_positions[d.a]) * fps);
  // Every local rotation below the root.
  for (int j = 1; j < db.joints(); ++j) {
    const Vec3 src_w = angular_velocity(db.rotation(s.a, j), db.rotation(s.b, j), 1.0f / fps);
    const Vec3 dst_w = angular_velocity(db.rotation(d.a, j), db.rotation(d.b, j), 1.0f / fps);
    inertialize_transition(offset_rotations_[j], offset_angular_velocities_[j], db.rotation(frame_, j), src_w,
                           db.rotation(dst, j), dst_w);
  }
}

void Matcher::decay_offsets(float dt) {
  const float h = config_.inertialize_halflife;
  decay_spring_damper_exact(offset_positions_[1], offset_velocities_[1], h, dt);
  for (int j = 1; j < db_->joints(); ++j)
    decay_spring_damper_exact(offset_rotations_[j], offset_angular_velocities_[j], h, dt);
}

void Matcher::step_root(float dt) {
  // Local velocities; midpoint rotation keeps curved paths accurate at any step size.
  const Vec3& v = db_->root_velocities[frame_];
  const Vec3& w = db_->root_angular_velocities[frame_];
  const Quat half = quat_from_scaled_angle_axis(w * (0.5f * dt));
  const Quat mid = root_rotation_ * half;
  root_position_ += mid * (v * dt);
  root_rotation_ = (mid * half).normalized();
}

void Matcher::next_frame() {
  const FrameRange r = clip_range_of(*db_, frame_);
  const bool at_clip_end = frame_ + 1 >= r.stop;
  if (!at_clip_end) ++frame_;
  search_timer_ += 1.0f / db_->fps;
  // At a clip's last frame a search is forced. (Its last second is not searchable, its trajectory
  // running past the end, but it plays on: a search forced where that part begins returned a frame
  // just played, and a transition to the last searchable frame was undone one frame later.)
  const bool forced = at_clip_end;
  const bool due = config_.search_interval > 0.0f && has_trajectory_ &&
                   search_timer_ >= config_.search_interval - 0.5f / db_->fps;
  if (forced || due) search_with(has_trajectory_ ? trajectory_.data() : db_->feature(frame_) + feature::kTrajectoryBegin);
}

void Matcher::advance(float dt) {
  if (!std::isfinite(dt) || dt < 0.0f) throw std::invalid_argument("Matcher::advance: dt must be finite and >= 0");
  float remaining = dt * db_->fps;  // in frames
  while (remaining > kFrameEps) {
    const float step = std::min(remaining, 1.0f - frame_fraction_);
    step_root(step / db_->fps);
    if (config_.full_pose) decay_offsets(step / db_->fps);
    frame_fraction_ += step;
    remaining -= step;
    if (frame_fraction_ >= 1.0f - kFrameEps) {
      frame_fraction_ = 0.0f;
      next_frame();
      if (frame_listener_.fn) {
        if (config_.full_pose) update_pose();
        frame_listener_.fn(*this);
      }
    }
  }
  if (config_.full_pose) update_pose();
}

void Matcher::update_pose() {
  const Database& db = *db_;
  const int J = db.joints();
  local_positions_[0] = root_position_;
  local_rotations_[0] = root_rotation_;
  local_positions_[1] = db.hip_positions[frame_] + offset_positions_[1];
  for (int j = 2; j < J; ++j) local_positions_[j] = db.skeleton.offsets[j];
  for (int j = 1; j < J; ++j)
    local_rotations_[j] = (quat_from_scaled_angle_axis(offset_rotations_[j]) * db.rotation(frame_, j)).normalized();
  forward_kinematics(db.skeleton, local_positions_.data(), local_rotations_.data(), world_positions_.data(),
                     world_rotations_.data());
}

Vec3 Matcher::to_local(const Vec3& world_point) const { return root_rotation_.conjugate() * (world_point - root_position_); }
Vec3 Matcher::to_world(const Vec3& local_point) const { return root_rotation_ * local_point + root_position_; }

}  // namespace mmrl
