#pragma once
#include "shared/anim/skeleton.h"

namespace mmrl {

// Forward kinematics: local pose -> world (global) pose for every joint.
// Arrays have skeleton.size() entries. The root's local transform is its world transform.
void forward_kinematics(const Skeleton& skeleton, const Vec3* local_positions, const Quat* local_rotations,
                        Vec3* world_positions, Quat* world_rotations);

// World pose of one frame of a clip.
void clip_world_pose(const Skeleton& skeleton, const Clip& clip, int frame, Vec3* world_positions,
                     Quat* world_rotations);

}  // namespace mmrl
