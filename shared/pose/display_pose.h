#pragma once
// What a viewer is shown of a matcher: its pose after each played frame with the feet locked on contacts
// (switchable), the skinning matrices of that pose, and foot skate measured before and after the lock.
#include <vector>

#include "shared/matcher/matcher.h"
#include "shared/pose/foot_lock.h"
#include "shared/pose/foot_skate.h"

namespace mmrl {

class DisplayPose {
 public:
  explicit DisplayPose(const Database& db, FootLockConfig config = {});

  void reset();  // a new episode or a teleport: locks let go, nothing is differenced across
  // After each database frame the matcher played (full pose), dt its seconds.
  void update(const Matcher& matcher, float dt);
  void set_foot_lock(bool on);
  bool foot_lock() const { return lock_on_; }

  const std::vector<Vec3>& positions() const { return positions_; }
  const std::vector<Quat>& rotations() const { return rotations_; }
  void write_skin(float* out) const;  // joints * kSkinFloats
  const std::vector<Vec3>& rest() const { return rest_; }
  const FootLock& lock() const { return lock_; }
  // Foot skate of the animation as played (before the lock) and of the pose shown.
  const FootSkateMeter& skate_played() const { return played_; }
  const FootSkateMeter& skate_shown() const { return shown_; }
  void clear_skate();

 private:
  const Database* db_;
  FootLock lock_;
  bool lock_on_ = true;
  std::vector<Vec3> rest_, positions_;
  std::vector<Quat> rotations_;
  FootSkateMeter played_, shown_;
};

}  // namespace mmrl
