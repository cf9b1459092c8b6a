#include "shared/quality/arrival_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmrl {
namespace {

Vec3 ground(const Vec3& v) { return Vec3(v.x(), 0.0f, v.z()); }

}  // namespace

ArrivalTracker::ArrivalTracker(float fps, ArrivalConfig config) : fps_(fps), config_(config) {
  if (!(fps > 0.0f)) throw std::invalid_argument("ArrivalTracker: fps must be > 0");
  if (!(config.settle_speed > 0.0f) || !(config.settle_hold >= 0.0f) || !(config.settle_window >= 0.0f) ||
      !(config.near_radius > 0.0f))
    throw std::invalid_argument("ArrivalTracker: radii, speeds and times must be positive");
}

void ArrivalTracker::begin(const Vec3& goal, const Vec3& root_position) {
  run_ = ArrivalRun{};
  goal_ = ground(goal);
  prev_ = ground(root_position);
  approach_ = Vec3::Zero();
  frames_ = 0;
  rest_since_ = settled_at_ = -1;
  run_.final_distance = (goal_ - prev_).norm();
}

void ArrivalTracker::add_frame(const Vec3& root_position) {
  const Vec3 p = ground(root_position);
  ++frames_;
  const double t = frames_ / static_cast<double>(fps_);
  run_.seconds = t;
  const float speed = (p - prev_).norm() * fps_;
  prev_ = p;
  const Vec3 to_goal = goal_ - p;
  const float d = to_goal.norm();
  run_.final_distance = d;
  run_.final_speed = speed;
  if (!run_.near && d < config_.near_radius) {
    run_.near = true;
    approach_ = d > 1e-6f ? Vec3(to_goal / d) : Vec3::Zero();
  }
  if (run_.near) run_.overshoot = std::max(run_.overshoot, static_cast<double>((p - goal_).dot(approach_)));
  // Rest: a stretch below settle_speed; it counts once it has lasted settle_hold.
  if (speed < config_.settle_speed) {
    if (rest_since_ < 0) rest_since_ = t;
  } else {
    rest_since_ = -1;
  }
  if (settled_at_ >= 0) {
    run_.speed_after_settle = std::max(run_.speed_after_settle, static_cast<double>(speed));
  } else if (run_.success && rest_since_ >= 0 && t - rest_since_ >= config_.settle_hold - 0.5 / fps_) {
    settled_at_ = std::max(rest_since_, run_.time_to_target);
    run_.settle_seconds = settled_at_ - run_.time_to_target;
    run_.settled = run_.settle_seconds <= config_.settle_window + 1e-9;
  }
}

void ArrivalTracker::mark_success() {
  if (run_.success) return;
  run_.success = true;
  run_.time_to_target = frames_ / static_cast<double>(fps_);
}

ArrivalSummary summarize_arrivals(const std::vector<ArrivalRun>& runs) {
  ArrivalSummary s;
  std::vector<float> time, over, settle, dist, after;
  for (const ArrivalRun& r : runs) {
    ++s.runs;
    if (r.near) ++s.near, over.push_back(static_cast<float>(r.overshoot));
    if (!r.success) continue;
    ++s.successes;
    time.push_back(static_cast<float>(r.time_to_target));
    dist.push_back(static_cast<float>(r.final_distance));
    if (r.settled) {
      ++s.settled;
      settle.push_back(static_cast<float>(r.settle_seconds));
      after.push_back(static_cast<float>(r.speed_after_settle));
    }
  }
  s.success_ratio = s.runs ? s.successes / static_cast<double>(s.runs) : 0.0;
  s.settled_ratio = s.successes ? s.settled / static_cast<double>(s.successes) : 0.0;
  s.time_to_target = summarize(time);
  s.overshoot = summarize(over);
  s.settle_seconds = summarize(settle);
  s.final_distance = summarize(dist);
  s.speed_after_settle = summarize(after);
  return s;
}

}  // namespace mmrl
