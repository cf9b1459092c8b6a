#include "shared/anim/kinematics.h"

namespace mmrl {

void forward_kinematics(const Skeleton& skeleton, const Vec3* local_positions, const Quat* local_rotations,
                        Vec3* world_positions, Quat* world_rotations) {
  for (int j = 0; j < skeleton.size(); ++j) {
    int p = skeleton.parents[j];
    if (p < 0) {
      world_positions[j] = local_positions[j];
      world_rotations[j] = local_rotations[j];
    } else {
      world_positions[j] = world_positions[p] + world_rotations[p] * local_positions[j];
      world_rotations[j] = (world_rotations[p] * local_rotations[j]).normalized();
    }
  }
}

void clip_world_pose(const Skeleton& skeleton, const Clip& clip, int frame, Vec3* world_positions,
                     Quat* world_rotations) {
  const int J = skeleton.size();
  forward_kinematics(skeleton, &clip.positions[static_cast<size_t>(frame) * J],
                     &clip.rotations[static_cast<size_t>(frame) * J], world_positions, world_rotations);
}

}  // namespace mmrl
