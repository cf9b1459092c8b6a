#include "shared/quality/motion_quality.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/anim/quat.h"

namespace mmrl {
namespace {

constexpr float kPi = 3.14159265358979f;

float horizontal(const Vec3& v) { return std::hypot(v.x(), v.z()); }

float wrap_angle(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

QualityMeter::QualityMeter(const Database& db, QualityThresholds thresholds)
    : db_(&db), thresholds_(thresholds), skate_meter_(db) {
  if (db.frames <= 0 || db.joints() < 2) throw std::invalid_argument("QualityMeter: the database has no frames or pose");
  if (db.roles.hips < 0 || db.roles.left_foot < 0 || db.roles.right_foot < 0)
    throw std::invalid_argument("QualityMeter: the database has no hips or feet roles");
  if (db.contacts.size() != static_cast<size_t>(db.frames) || db.hip_positions.size() != static_cast<size_t>(db.frames))
    throw std::invalid_argument("QualityMeter: the database has no contact labels or hip positions per frame");
  // The root stays on the ground and turns about +Y only, so the hips' height is the local one.
  hip_min_ = hip_max_ = db.hip_positions[0].y();
  for (const Vec3& h : db.hip_positions) hip_min_ = std::min(hip_min_, h.y()), hip_max_ = std::max(hip_max_, h.y());
  prev_local_.resize(db.joints());
  local_.resize(db.joints());
}

void QualityMeter::add(const Matcher& m) {
  if (!m.config().full_pose) throw std::logic_error("QualityMeter: the matcher plays without its pose (full_pose off)");
  add(PlayedFrame{m.frame(), m.world_positions().data(), m.root_rotation()});
}

void QualityMeter::add(const PlayedFrame& p) {
  const Database& db = *db_;
  if (p.frame < 0 || p.frame >= db.frames || !p.joints) throw std::invalid_argument("QualityMeter::add: no such frame");
  const int J = db.joints();
  const float fps = db.fps;
  const Vec3 root = p.joints[0];
  const Quat inv = p.root_rotation.conjugate();
  for (int j = 0; j < J; ++j) local_[j] = inv * (p.joints[j] - root);
  const float yaw = heading_of(p.root_rotation);
  const int roles[2][2] = {{db.roles.left_foot, db.roles.left_toe}, {db.roles.right_foot, db.roles.right_toe}};
  Vec3 feet[2][2];
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 2; ++k) feet[s][k] = p.joints[roles[s][k] >= 0 ? roles[s][k] : roles[s][0]];
  skate_meter_.add(p.frame, p.joints, 1.0f / fps);
  for (int s = 0; s < 2; ++s)
    if (skate_meter_.last_speed(s) >= 0.0f) skate_[s].push_back(skate_meter_.last_speed(s));

  ++frames_;
  const float hip = p.joints[db.roles.hips].y();
  hip_.push_back(hip);
  if (hip < hip_min_ - 1e-4f || hip > hip_max_ + 1e-4f) ++hip_outside_;
  for (int s = 0; s < 2; ++s)
    if (db.contacts[p.frame][s]) planted_height_.push_back(std::min(feet[s][0].y(), feet[s][1].y()));

  if (has_prev_) {
    ++differenced_;
    float change = 0;
    for (int j = 0; j < J; ++j) change = std::max(change, (local_[j] - prev_local_[j]).norm());
    pose_change_.push_back(change);
    const Vec3 velocity = (root - prev_root_) * fps;
    const float speed = horizontal(velocity);
    speed_.push_back(speed);
    if (has_prev_velocity_) {
      Vec3 dv = (velocity - prev_velocity_) * fps;
      acceleration_.push_back(horizontal(dv));
    }
    yaw_rate_.push_back(std::abs(wrap_angle(yaw - prev_yaw_)) * fps);
    if (change * fps < thresholds_.still_pose_speed && speed > thresholds_.glide_root_speed) ++frozen_;
    if (p.frame == prev_frame_) {
      ++held_;
    } else if (p.frame != prev_frame_ + 1 || db.clip_of(p.frame) != db.clip_of(prev_frame_)) {
      ++transitions_;
      pose_jump_.push_back(change);
      if (db.clip_of(p.frame) == db.clip_of(prev_frame_) && p.frame < prev_frame_ &&
          prev_frame_ - p.frame < Matcher::kRewindFrames)
        ++rewinds_;
    }
    prev_velocity_ = velocity;
    has_prev_velocity_ = true;
  }
  has_prev_ = true;
  prev_frame_ = p.frame;
  std::swap(prev_local_, local_);
  prev_root_ = root;
  prev_yaw_ = yaw;
}

void QualityMeter::merge(const QualityMeter& o) {
  if (o.db_ != db_) throw std::invalid_argument("QualityMeter::merge: meters of different databases");
  frames_ += o.frames_, differenced_ += o.differenced_, frozen_ += o.frozen_, held_ += o.held_;
  transitions_ += o.transitions_, rewinds_ += o.rewinds_, hip_outside_ += o.hip_outside_;
  for (int s = 0; s < 2; ++s) append(skate_[s], o.skate_[s]);
  append(planted_height_, o.planted_height_);
  append(pose_jump_, o.pose_jump_);
  append(pose_change_, o.pose_change_);
  append(speed_, o.speed_);
  append(acceleration_, o.acceleration_);
  append(yaw_rate_, o.yaw_rate_);
  append(hip_, o.hip_);
}

void QualityMeter::clear() {
  begin_sequence();
  skate_meter_.clear();
  frames_ = differenced_ = frozen_ = held_ = transitions_ = rewinds_ = hip_outside_ = 0;
  for (auto* v : {&skate_[0], &skate_[1], &planted_height_, &pose_jump_, &pose_change_, &speed_, &acceleration_,
                  &yaw_rate_, &hip_})
    v->clear();
}

MotionQuality QualityMeter::report() const {
  MotionQuality q;
  q.frames = frames_;
  q.seconds = frames_ / static_cast<double>(db_->fps);
  std::vector<float> both = skate_[0];
  append(both, skate_[1]);
  q.foot_skate = summarize(both);
  q.foot_skate_left_mean = summarize(skate_[0]).mean;
  q.foot_skate_right_mean = summarize(skate_[1]).mean;
  q.planted_foot_height = summarize(planted_height_);
  q.frozen_frames = frozen_;
  q.held_frames = held_;
  const double n = std::max(1, differenced_);
  q.frozen_ratio = frozen_ / n;
  q.held_ratio = held_ / n;
  q.transitions = transitions_;
  q.rewinds = rewinds_;
  q.transitions_per_second = differenced_ ? transitions_ * db_->fps / n : 0.0;
  q.pose_jump = summarize(pose_jump_);
  q.pose_change = summarize(pose_change_);
  q.root_speed = summarize(speed_);
  q.root_acceleration = summarize(acceleration_);
  q.yaw_rate = summarize(yaw_rate_);
  q.hip_height = summarize(hip_);
  q.hip_band_min = hip_min_;
  q.hip_band_max = hip_max_;
  q.hip_outside_ratio = frames_ ? hip_outside_ / static_cast<double>(frames_) : 0.0;
  return q;
}

}  // namespace mmrl
