#pragma once
// Holden-style simulation root of one clip: the hips projected to the ground and smoothed,
// facing from the hip axis (left->right upper legs) crossed with up, smoothed, heading only.
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/role_map.h"

namespace mmrl {

struct SimulationRoot {
  std::vector<Vec3> positions;  // world, y = 0
  std::vector<Quat> rotations;  // world, about +Y only
};

// world_positions/rotations: frames * joints world pose of the clip (source skeleton).
SimulationRoot compute_simulation_root(const std::vector<Vec3>& world_positions,
                                       const std::vector<Quat>& world_rotations, int frames, int joints,
                                       const RoleMap& roles, float position_sigma_frames,
                                       float facing_sigma_frames);

}  // namespace mmrl
