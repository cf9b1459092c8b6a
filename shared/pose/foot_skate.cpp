#include "shared/pose/foot_skate.h"

#include <algorithm>
#include <cmath>

namespace mmrl {

FootSkateMeter::FootSkateMeter(const Database& db) : db_(&db) {
  const RoleMap& r = db.roles;
  joints_[0][0] = r.left_foot, joints_[0][1] = r.left_toe >= 0 ? r.left_toe : r.left_foot;
  joints_[1][0] = r.right_foot, joints_[1][1] = r.right_toe >= 0 ? r.right_toe : r.right_foot;
}

void FootSkateMeter::clear() {
  has_previous_ = false;
  last_[0] = last_[1] = -1.0f;
  sum_ = 0;
  samples_ = 0;
}

void FootSkateMeter::add(int frame, const Vec3* P, float dt) {
  for (int s = 0; s < 2; ++s) {
    const Vec3 now[2] = {P[joints_[s][0]], P[joints_[s][1]]};
    last_[s] = -1.0f;
    if (has_previous_ && dt > 0.0f && db_->contacts[frame][s]) {
      float speed = 1e30f;
      for (int k = 0; k < 2; ++k) {
        const Vec3 d = now[k] - previous_[s][k];
        speed = std::min(speed, std::sqrt(d.x() * d.x() + d.z() * d.z()) / dt);
      }
      sum_ += speed;
      ++samples_;
      last_[s] = speed;
    }
    previous_[s][0] = now[0], previous_[s][1] = now[1];
  }
  has_previous_ = true;
}

}  // namespace mmrl
