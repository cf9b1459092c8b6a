#include "shared/db/database_pose.h"

#include <vector>

#include "shared/anim/kinematics.h"

namespace mmrl {

void database_local_pose(const Database& db, int f, bool root_at_origin, Vec3* positions, Quat* rotations) {
  const int J = db.joints();
  const Quat* R = &db.rotations[static_cast<size_t>(f) * J];
  for (int j = 0; j < J; ++j) {
    positions[j] = db.skeleton.offsets[j];
    rotations[j] = R[j];
  }
  positions[0] = root_at_origin ? Vec3::Zero() : db.root_positions[f];
  rotations[0] = root_at_origin ? Quat::Identity() : db.root_rotations[f];
  if (J > 1) positions[1] = db.hip_positions[f];
}

void database_global_pose(const Database& db, int f, bool root_at_origin, Vec3* positions, Quat* rotations) {
  const int J = db.joints();
  std::vector<Vec3> lp(J);
  std::vector<Quat> lr(J);
  database_local_pose(db, f, root_at_origin, lp.data(), lr.data());
  forward_kinematics(db.skeleton, lp.data(), lr.data(), positions, rotations);
}

}  // namespace mmrl
