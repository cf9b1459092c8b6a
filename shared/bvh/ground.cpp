#include "shared/bvh/ground.h"

#include <algorithm>
#include <limits>

#include "shared/anim/kinematics.h"

namespace mmrl {

float robust_floor(std::vector<float> heights, float margin) {
  if (heights.empty()) return 0.0f;
  std::sort(heights.begin(), heights.end());
  const float p5 = heights[static_cast<size_t>(0.05 * static_cast<double>(heights.size() - 1))];
  return *std::lower_bound(heights.begin(), heights.end(), p5 - margin);
}

std::vector<int> foot_contact_joints(const RoleMap& r) {
  std::vector<int> out;
  for (int j : {r.left_foot, r.left_toe, r.right_foot, r.right_toe})
    if (j >= 0 && std::find(out.begin(), out.end(), j) == out.end()) out.push_back(j);
  return out;
}

float estimate_ground(const Skeleton& skeleton, const RoleMap& roles, const Clip& clip) {
  const std::vector<int> feet = foot_contact_joints(roles);
  if (feet.empty()) return 0.0f;
  const int J = skeleton.size();
  std::vector<Vec3> p(J);
  std::vector<Quat> q(J);
  std::vector<float> lowest(clip.frames);
  for (int f = 0; f < clip.frames; ++f) {
    clip_world_pose(skeleton, clip, f, p.data(), q.data());
    float h = std::numeric_limits<float>::infinity();
    for (int j : feet) h = std::min(h, p[j].y());
    lowest[f] = h;
  }
  return robust_floor(std::move(lowest));
}

}  // namespace mmrl
