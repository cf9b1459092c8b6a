#include "shared/pose/display_pose.h"

#include <stdexcept>

#include "shared/pose/skinning.h"

namespace mmrl {

DisplayPose::DisplayPose(const Database& db, FootLockConfig config)
    : db_(&db), lock_(db, config), rest_(rest_positions(db.skeleton)), positions_(db.joints(), Vec3::Zero()),
      rotations_(db.joints(), Quat::Identity()), played_(db), shown_(db) {}

void DisplayPose::reset() {
  lock_.reset();
  played_.begin_sequence();
  shown_.begin_sequence();
}

void DisplayPose::set_foot_lock(bool on) {
  if (on != lock_on_) lock_.reset();
  lock_on_ = on;
  shown_.begin_sequence();
}

void DisplayPose::clear_skate() {
  played_.clear();
  shown_.clear();
}

void DisplayPose::update(const Matcher& m, float dt) {
  if (!m.config().full_pose) throw std::logic_error("DisplayPose: the matcher must play the full pose");
  positions_ = m.world_positions();
  rotations_ = m.world_rotations();
  played_.add(m.frame(), positions_.data(), dt);
  if (lock_on_) lock_.apply(m.frame(), dt, positions_.data(), rotations_.data());
  shown_.add(m.frame(), positions_.data(), dt);
}

void DisplayPose::write_skin(float* out) const { skin_matrices(rest_, positions_.data(), rotations_.data(), out); }

}  // namespace mmrl
