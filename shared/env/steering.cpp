#include "shared/env/steering.h"

#include <cmath>
#include <stdexcept>

namespace mmrl {

void steering_action(const Matcher& m, const Vec2& velocity, const Vec2& facing, const BaselineConfig& springs,
                     float* action12) {
  if (!velocity.allFinite() || !facing.allFinite())
    throw std::invalid_argument("steering: velocity and facing must be finite");
  // Into the root frame (the springs' frame): rotate by the inverse of the root's rotation.
  const Quat inv = m.root_rotation().conjugate();
  const Vec3 v = inv * Vec3(velocity.x(), 0.0f, velocity.y());
  const Vec3 f = inv * Vec3(facing.x(), 0.0f, facing.y());
  SpringDesire d;
  d.velocity = Vec3(v.x(), 0.0f, v.z());
  if (std::hypot(f.x(), f.z()) > 1e-4f) d.rotation = quat_from_heading(std::atan2(f.x(), f.z()));
  spring_trajectory_action(m, springs, [&](int, const Vec3&, const Quat&) { return d; }, action12);
}

}  // namespace mmrl
