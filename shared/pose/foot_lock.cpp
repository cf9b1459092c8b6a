#include "shared/pose/foot_lock.h"

#include <stdexcept>

#include "shared/matcher/spring.h"

namespace mmrl {

FootLock::FootLock(const Database& db, FootLockConfig config) : db_(&db), config_(config) {
  if (!(config.unlock_radius > 0.0f) || !(config.blend_halflife > 0.0f))
    throw std::invalid_argument("FootLockConfig: unlock_radius and blend_halflife must be > 0");
  const RoleMap& r = db.roles;
  const int legs[2][4] = {{r.left_upper_leg, r.left_knee, r.left_foot, r.left_toe},
                          {r.right_upper_leg, r.right_knee, r.right_foot, r.right_toe}};
  for (int s = 0; s < 2; ++s) {
    feet_[s].leg = make_leg_chain(db.skeleton.parents, legs[s][0], legs[s][1], legs[s][2]);
    feet_[s].point = legs[s][3] >= 0 ? legs[s][3] : legs[s][2];
  }
}

void FootLock::reset() {
  for (Foot& f : feet_) {
    f.locked = f.seen = false;
    f.offset.setZero();
    f.offset_velocity.setZero();
  }
}

void FootLock::apply(int frame, float dt, Vec3* P, Quat* R) {
  if (frame < 0 || frame >= db_->frames) throw std::out_of_range("FootLock: frame out of range");
  const Vec3 forward = R[0] * Vec3::UnitZ();
  for (int s = 0; s < 2; ++s) {
    Foot& f = feet_[s];
    const Vec3 animated = P[f.point];
    const Vec3 animated_velocity = f.seen && dt > 0.0f ? Vec3((animated - f.previous) / dt) : Vec3::Zero();
    f.previous = animated;
    f.seen = true;
    const bool contact = db_->contacts[frame][s] != 0;
    if (f.locked && (!contact || (f.lock - animated).norm() > config_.unlock_radius)) {
      // Let go: the offset carries the foot from the lock back onto the animation, from standing still.
      f.locked = false;
      f.offset = f.lock - animated;
      f.offset_velocity = -animated_velocity;
    } else if (!f.locked) {
      decay_spring_damper_exact(f.offset, f.offset_velocity, config_.blend_halflife, dt);
    }
    if (contact && !f.locked && f.offset.norm() <= config_.unlock_radius) {
      f.locked = true;
      f.lock = animated + f.offset;  // where the foot is shown now: no jump
    }
    const Vec3 target = f.locked ? f.lock : Vec3(animated + f.offset);
    if ((target - animated).squaredNorm() < 1e-10f) continue;
    // IK on the ankle; the planted point follows it because the foot keeps its rotation.
    solve_leg_ik(f.leg, P[f.leg.end] + (target - animated), forward, P, R);
  }
}

}  // namespace mmrl
