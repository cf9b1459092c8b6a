#pragma once
// Skinning matrices for a mesh modelled on the skeleton's rest pose (every local rotation the identity, so
// every rest world rotation is too): joint j moves a rest-pose vertex v to R_j (v - rest_j) + p_j. Written as
// the 3 rows of a 3x4 matrix, 12 floats per joint: what the page's vertex shader reads from a texture.
#include <vector>

#include "shared/anim/skeleton.h"

namespace mmrl {

constexpr int kSkinFloats = 12;  // per joint

// World positions of the rest pose, the root at the origin.
std::vector<Vec3> rest_positions(const Skeleton& skeleton);

void skin_matrices(const std::vector<Vec3>& rest, const Vec3* positions, const Quat* rotations, float* out);

}  // namespace mmrl
