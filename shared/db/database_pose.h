#pragma once
// Forward kinematics of database frames (joint 0 = simulation root, joint 1 = hips local to it).
#include "shared/db/database.h"

namespace mmrl {

// Local pose of frame f into joints-sized arrays. With root_at_origin the root is the identity,
// so the FK result is directly in the root's local frame.
void database_local_pose(const Database& db, int f, bool root_at_origin, Vec3* positions, Quat* rotations);

// Pose after FK, every joint: world (root_at_origin = false) or root-local (true).
void database_global_pose(const Database& db, int f, bool root_at_origin, Vec3* positions, Quat* rotations);

}  // namespace mmrl
