#include "shared/pose/leg_ik.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/anim/quat.h"

namespace mmrl {
namespace {

std::vector<int> subtree_of(const std::vector<int>& parents, int j) {
  std::vector<char> in(parents.size(), 0);
  std::vector<int> out{j};
  in[j] = 1;
  for (size_t k = j + 1; k < parents.size(); ++k)
    if (parents[k] >= 0 && in[parents[k]]) in[k] = 1, out.push_back(static_cast<int>(k));
  return out;
}

bool descends(const std::vector<int>& parents, int j, int ancestor) {
  for (int k = j; k >= 0; k = parents[k])
    if (k == ancestor) return k != j;
  return false;
}

float angle_between(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)); }

}  // namespace

LegChain make_leg_chain(const std::vector<int>& parents, int root, int mid, int end) {
  const int n = static_cast<int>(parents.size());
  if (root < 0 || mid < 0 || end < 0 || root >= n || mid >= n || end >= n || !descends(parents, mid, root) ||
      !descends(parents, end, mid))
    throw std::invalid_argument("leg IK: the chain must be root -> mid -> end down the hierarchy");
  LegChain c;
  c.root = root, c.mid = mid, c.end = end;
  c.root_subtree = subtree_of(parents, root);
  c.mid_subtree = subtree_of(parents, mid);
  c.end_subtree = subtree_of(parents, end);
  return c;
}

void rotate_joints(const std::vector<int>& subtree, const Quat& r, const Vec3& pivot, Vec3* positions, Quat* rotations) {
  for (int k : subtree) {
    positions[k] = pivot + r * (positions[k] - pivot);
    rotations[k] = (r * rotations[k]).normalized();
  }
}

void solve_leg_ik(const LegChain& chain, const Vec3& target, const Vec3& forward, Vec3* P, Quat* R, float margin) {
  const Vec3 a = P[chain.root], b = P[chain.mid], c = P[chain.end];
  const float lab = (b - a).norm(), lcb = (b - c).norm();
  if (lab < 1e-5f || lcb < 1e-5f || !target.allFinite()) return;
  const Quat end_rotation = R[chain.end];
  // The target within reach (never fully straight, never folded onto itself).
  Vec3 to_target = target - a;
  float lat = to_target.norm();
  const float reach = std::max(lab + lcb - margin, 1e-4f), fold = std::abs(lab - lcb) + margin;
  if (lat < 1e-6f) to_target = c - a, lat = to_target.norm();
  const Vec3 t = a + to_target / lat * std::clamp(lat, fold, reach);
  lat = (t - a).norm();

  // The bend's axis: across the plane of the leg, or, for a straight leg, across its forward direction.
  Vec3 axis = (c - a).cross(b - a);
  if (axis.squaredNorm() < 1e-10f * lab * lab * lcb * lcb) axis = (c - a).cross(forward);
  if (axis.squaredNorm() < 1e-12f) return;
  axis.normalize();

  const float ac_ab_0 = angle_between(c - a, b - a), ba_bc_0 = angle_between(a - b, c - b);
  const float ac_ab_1 = std::acos(std::clamp((lab * lab + lat * lat - lcb * lcb) / (2.0f * lab * lat), -1.0f, 1.0f));
  const float ba_bc_1 = std::acos(std::clamp((lab * lab + lcb * lcb - lat * lat) / (2.0f * lab * lcb), -1.0f, 1.0f));
  // Knee to the new angle, hip to the new angle between thigh and the root->end line, then that line onto the target.
  rotate_joints(chain.mid_subtree, quat_from_angle_axis(ba_bc_1 - ba_bc_0, axis), b, P, R);
  rotate_joints(chain.root_subtree, quat_from_angle_axis(ac_ab_1 - ac_ab_0, axis), a, P, R);
  const Vec3 ca = (P[chain.end] - a).normalized(), ta = (t - a).normalized();
  const Vec3 swing = ca.cross(ta);
  if (swing.squaredNorm() > 1e-14f) rotate_joints(chain.root_subtree, quat_from_angle_axis(angle_between(ca, ta), swing), a, P, R);
  // The foot keeps the angle it had.
  rotate_joints(chain.end_subtree, (end_rotation * R[chain.end].conjugate()).normalized(), P[chain.end], P, R);
}

}  // namespace mmrl
