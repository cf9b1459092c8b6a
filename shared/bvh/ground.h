#pragma once
// Where the floor is under a clip, estimated so that a few bad frames cannot set it.
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/role_map.h"

namespace mmrl {

// The lowest of `heights` that is not an outlier: values more than `margin` below the 5th percentile are
// ignored. On clean data this is the minimum; one sunken frame (or a few percent of them) no longer is.
float robust_floor(std::vector<float> heights, float margin = 0.03f);

// Joints a foot touches the ground with: each foot and, when distinct, its toe.
std::vector<int> foot_contact_joints(const RoleMap& roles);

// Height (skeleton units, Y up) of the robust floor of a clip's lowest foot contact point, frame by frame.
float estimate_ground(const Skeleton& skeleton, const RoleMap& roles, const Clip& clip);

}  // namespace mmrl
