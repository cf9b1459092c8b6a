#pragma once
// Retargeting: a clip captured on one rig, played on another. Joints are mapped by role (then by name),
// each mapped joint takes the source joint's world rotation times a rest-pose alignment, joints without
// a counterpart keep their rest rotation, and the root's height and path are scaled by leg length. Legs of
// other proportions would then slide their planted feet, so each leg is bent (two-bone IK, knee in its
// plane) to put its ankle where the source's ankle is, scaled the same way: planted feet stay planted.
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/role_map.h"

namespace mmrl {

// Same joint names, parents and (within `tolerance`, skeleton units) offsets: clips need no retargeting.
bool same_rig(const Skeleton& a, const Skeleton& b, float tolerance = 1e-4f);

class Retargeter {
 public:
  // Both rigs in metres, Y up, rest pose = all rotations identity. Throws std::invalid_argument when
  // either lacks the roles it needs (hips, upper legs, knees, feet).
  Retargeter(const Skeleton& source, const RoleMap& source_roles, const Skeleton& target, const RoleMap& target_roles,
             bool foot_ik = true);

  Clip retarget(const Clip& clip) const;  // clip on the source skeleton -> same frames on the target

  float scale() const { return scale_; }  // target leg length / source leg length
  int mapped_joints() const;               // target joints that follow a source joint
  const std::vector<int>& source_of() const { return source_of_; }  // per target joint, -1 = rest rotation

 private:
  Skeleton source_, target_;
  int source_hips_ = -1, target_hips_ = -1;
  float scale_ = 1.0f;
  bool foot_ik_ = true;
  RoleMap source_roles_, target_roles_;
  std::vector<int> source_of_;
  std::vector<Quat> align_;  // per target joint: target world rotation = source world rotation * align
};

}  // namespace mmrl
