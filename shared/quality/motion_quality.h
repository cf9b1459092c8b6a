#pragma once
// How natural the motion a viewer sees is, measured on the frames actually played (1/60 s each):
// foot skate, frozen poses that glide, held frames, transitions and their pose jumps, and the
// root's kinematics. Whoever plays feeds it frame by frame (native eval, the wasm Character), so
// `mmrl eval` and the page report the same figures; captured_quality() plays the database's clips
// straight through it, the envelope the controllers are judged against.
#include <vector>

#include "shared/matcher/matcher.h"
#include "shared/pose/foot_skate.h"
#include "shared/quality/distribution.h"

namespace mmrl {

struct QualityThresholds {
  float glide_root_speed = 0.3f;  // m/s: a root faster than this under a still pose glides
  float still_pose_speed = 0.1f;  // m/s: every joint slower than this in the root's frame = a still pose
};

// One played frame as the viewer sees it.
struct PlayedFrame {
  int frame = -1;                        // database frame on screen (its contact labels apply)
  const Vec3* joints = nullptr;          // world positions of every joint, joint 0 = the simulation root
  Quat root_rotation = Quat::Identity(); // the root's world rotation (heading)
};

struct MotionQuality {
  int frames = 0;        // played frames measured
  double seconds = 0;    // the same in seconds
  // Horizontal speed of a foot's planted point (the slower of ankle and toe) while the frame's
  // contact label says planted: both feet pooled, and the mean of each.
  Distribution foot_skate;
  double foot_skate_left_mean = 0, foot_skate_right_mean = 0;
  Distribution planted_foot_height;  // m, the lower of ankle and toe while planted
  // Still pose (every joint slower than still_pose_speed in the root frame) on a root faster than
  // glide_root_speed; and the same database frame on consecutive played frames.
  int frozen_frames = 0, held_frames = 0;
  double frozen_ratio = 0, held_ratio = 0;
  // A played frame that is not the next frame of the same clip (nor the same frame).
  int transitions = 0;
  double transitions_per_second = 0;
  // Transitions that show again a frame of the clip shown less than Matcher::kRewindFrames frames
  // before: replaying what was just played (a loop; the frozen glide replays one frame).
  int rewinds = 0;
  Distribution pose_jump;    // m: largest root-relative joint displacement from the previous frame, at transitions
  Distribution pose_change;  // m: the same on every frame (the scale of ordinary motion)
  Distribution root_speed;          // m/s, horizontal
  Distribution root_acceleration;   // m/s^2, horizontal
  Distribution yaw_rate;            // rad/s, absolute
  Distribution hip_height;          // m
  float hip_band_min = 0, hip_band_max = 0;  // the database's hip heights (every frame)
  double hip_outside_ratio = 0;              // played frames with the hips outside that band
};

class QualityMeter {
 public:
  explicit QualityMeter(const Database& db, QualityThresholds thresholds = {});

  // The next frame has no predecessor (a reset, another clip): nothing is differenced across.
  void begin_sequence() { has_prev_ = false; has_prev_velocity_ = false; skate_meter_.begin_sequence(); }
  void add(const PlayedFrame& frame);
  void add(const Matcher& matcher);  // the matcher's frame and pose (needs MatcherConfig::full_pose)
  void merge(const QualityMeter& other);  // appends another meter's samples (same database)
  void clear();                            // forgets every sample
  MotionQuality report() const;
  const QualityThresholds& thresholds() const { return thresholds_; }

 private:
  const Database* db_;
  QualityThresholds thresholds_;
  float hip_min_ = 0, hip_max_ = 0;
  // The previous frame.
  bool has_prev_ = false, has_prev_velocity_ = false;
  int prev_frame_ = -1;
  std::vector<Vec3> prev_local_;
  Vec3 prev_root_ = Vec3::Zero(), prev_velocity_ = Vec3::Zero();
  float prev_yaw_ = 0;
  FootSkateMeter skate_meter_;  // foot skate, as the page's foot-lock figures measure it
  std::vector<Vec3> local_;
  // Samples.
  int frames_ = 0, differenced_ = 0, frozen_ = 0, held_ = 0, transitions_ = 0, rewinds_ = 0, hip_outside_ = 0;
  std::vector<float> skate_[2], planted_height_, pose_jump_, pose_change_, speed_, acceleration_, yaw_rate_, hip_;
};

}  // namespace mmrl
