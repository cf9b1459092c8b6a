#include "shared/pose/foot_lock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/anim/quat.h"
#include "shared/matcher/spring.h"

namespace mmrl {
namespace {

// A toe held beyond what the leg can reach (mostly behind it, late in a stance that a transition
// lengthened): the foot turns so that the heel lifts, as at push-off, by the least angle (at most
// max_angle) that brings the ankle within the leg's reach of the hip with the toe on its target. Without
// it the stretched leg drags the toe off its lock. Turns the foot's joints about the ankle, in place.
void pivot_on_toe(const LegChain& leg, int toe, const Vec3& toe_target, float max_angle, Vec3* P, Quat* R) {
  const Vec3 hip = P[leg.root];
  const float reach = (P[leg.mid] - hip).norm() + (P[leg.end] - P[leg.mid]).norm() - 0.01f;
  const Vec3 offset = P[leg.end] - P[toe];  // toe -> ankle
  const float r = offset.norm();
  if (r < 1e-5f || (toe_target + offset - hip).norm() <= reach) return;
  Vec3 w = hip - toe_target;
  const float d = w.norm();
  if (d < 1e-5f) return;
  w /= d;
  const Vec3 u = offset / r;
  // The ankle within reach: its angle from the toe->hip line at most acos(need).
  const float need = std::min(1.0f, (r * r + d * d - reach * reach) / (2.0f * r * d));
  const float now = u.dot(w);
  Vec3 axis = u.cross(w);
  if (now >= need || axis.squaredNorm() < 1e-12f) return;
  const float angle = std::min(max_angle, std::acos(std::clamp(now, -1.0f, 1.0f)) - std::acos(std::clamp(need, -1.0f, 1.0f)));
  // Turn the foot about the ankle (the IK then carries the ankle so that the toe lands on its target).
  rotate_joints(leg.end_subtree, quat_from_angle_axis(angle, axis.normalized()), P[leg.end], P, R);
}

}  // namespace

FootLock::FootLock(const Database& db, FootLockConfig config) : db_(&db), config_(config) {
  if (!(config.unlock_radius > 0.0f) || !(config.blend_halflife > 0.0f) || !(config.toe_pivot_max >= 0.0f))
    throw std::invalid_argument("FootLockConfig: unlock_radius and blend_halflife must be > 0, toe_pivot_max >= 0");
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
    if (f.point != f.leg.end) pivot_on_toe(f.leg, f.point, target, config_.toe_pivot_max, P, R);
    // IK on the ankle; the planted point follows it because the foot keeps its (pivoted) rotation.
    solve_leg_ik(f.leg, P[f.leg.end] + (target - P[f.point]), forward, P, R);
  }
}

}  // namespace mmrl
