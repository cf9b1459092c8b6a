#pragma once
// Two-bone IK on a posed skeleton in world space (after Holden's controller.cpp, ik_two_bone): the knee
// bends and the hip swings so that the end joint (the ankle) reaches a target, in the plane the leg bends in.
#include <vector>

#include "shared/anim/types.h"

namespace mmrl {

// A chain root -> mid -> end of a skeleton, with the joints each of them moves (itself and its descendants).
struct LegChain {
  int root = -1, mid = -1, end = -1;
  std::vector<int> root_subtree, mid_subtree, end_subtree;
  bool valid() const { return root >= 0 && mid >= 0 && end >= 0; }
};

// parents[j] < j for every j > 0. Throws std::invalid_argument unless end descends from mid, and mid from root.
LegChain make_leg_chain(const std::vector<int>& parents, int root, int mid, int end);

// Rotates the joints of `subtree` (world positions and rotations) by `r` about `pivot`.
void rotate_joints(const std::vector<int>& subtree, const Quat& r, const Vec3& pivot, Vec3* positions, Quat* rotations);

// Moves the chain's end towards `target` (reached exactly when it lies within the leg's reach less `margin`;
// otherwise the leg points at it, stretched to that length). `forward`: the way knees bend when the leg is
// straight (the character's facing). The end joint keeps its world rotation (the foot keeps its angle).
void solve_leg_ik(const LegChain& chain, const Vec3& target, const Vec3& forward, Vec3* positions, Quat* rotations,
                  float margin = 0.005f);

}  // namespace mmrl
