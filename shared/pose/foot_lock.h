#pragma once
// Foot locking for playback (after Holden's controller.cpp): while the frame playing labels a foot in
// contact, its planted point (the toe, else the ankle) stays where it touched down and two-bone IK bends the
// leg to keep it there; when the contact ends - or the animation has moved more than unlock_radius away -
// the foot lets go and eases back onto the animation with a decaying offset. Display only: what the env,
// the features and the policy see is the animation itself.
#include <vector>

#include "shared/db/database.h"
#include "shared/pose/leg_ik.h"

namespace mmrl {

struct FootLockConfig {
  // m: a lock this far from the animated point is let go. A transition inside a stance moves the animated
  // foot by up to a stride from where it was planted; letting go at 0.2 m slid the foot back mid-stance.
  float unlock_radius = 0.4f;
  float blend_halflife = 0.1f;     // s: how fast an unlocked foot returns to the animation
  float toe_pivot_max = 0.7854f;   // rad (45 degrees): the most the foot turns about a held toe
};

class FootLock {
 public:
  // Needs the hips, legs and feet roles of the database (throws std::invalid_argument without them).
  explicit FootLock(const Database& db, FootLockConfig config = {});

  void reset();  // forget locks and offsets (a new episode, a teleport)
  // Adjusts the world pose of database frame `frame`, played for dt seconds, in place.
  void apply(int frame, float dt, Vec3* positions, Quat* rotations);
  bool locked(int side) const { return feet_[side].locked; }
  const Vec3& lock_point(int side) const { return feet_[side].lock; }
  int planted_joint(int side) const { return feet_[side].point; }

 private:
  struct Foot {
    LegChain leg;
    int point = -1;        // the planted point: toe, else the ankle
    bool locked = false;
    bool seen = false;     // an animated point of the frame before is known
    Vec3 lock = Vec3::Zero();
    Vec3 offset = Vec3::Zero(), offset_velocity = Vec3::Zero();  // shown minus animated, decaying
    Vec3 previous = Vec3::Zero();                                 // animated point of the frame before
  };
  const Database* db_;
  FootLockConfig config_;
  Foot feet_[2];
};

}  // namespace mmrl
