#pragma once
// Foot skate of what is played, frame by frame: the horizontal speed of a foot's planted point (the slower of
// ankle and toe, as `mmrl db info` measures the data) while the frame playing labels that foot in contact.
// The one implementation: the page's foot-lock figures (DisplayPose) and the motion-quality report
// (shared/quality/motion_quality.h) both measure with it.
#include "shared/db/database.h"

namespace mmrl {

class FootSkateMeter {
 public:
  explicit FootSkateMeter(const Database& db);
  void begin_sequence() { has_previous_ = false; }  // nothing is differenced across a reset
  // World positions of every joint of the frame shown, `frame` the database frame playing.
  void add(int frame, const Vec3* positions, float dt);
  // The speed (m/s) of each foot's planted point measured by the last add, or -1 where none was
  // (the foot not in contact, or nothing to difference against): QualityMeter's samples.
  float last_speed(int side) const { return last_[side]; }
  int samples() const { return samples_; }               // foot-frames in contact
  double mean_speed() const { return samples_ ? sum_ / samples_ : 0.0; }  // m/s
  double mean_cm_per_frame() const { return mean_speed() * 100.0 / db_->fps; }
  void clear();

 private:
  const Database* db_;
  int joints_[2][2];  // [side][ankle, toe]
  bool has_previous_ = false;
  Vec3 previous_[2][2];
  float last_[2] = {-1.0f, -1.0f};
  double sum_ = 0;
  int samples_ = 0;
};

}  // namespace mmrl
