#pragma once
// Other rigs for the same motion: joints added, rest poses changed, proportions changed. Each keeps the
// world motion of the joints it shares with the original (except where proportions change on purpose).
#include <functional>
#include <map>
#include <string>

#include "shared/anim/skeleton.h"

namespace mmrl::test {

// Depth-first order (parents first, each subtree together), as a BVH file lists joints.
inline void depth_first(Skeleton& s, Clip& c) {
  const int J = s.size();
  std::vector<int> order;
  std::function<void(int)> visit = [&](int j) {
    order.push_back(j);
    for (int k = 0; k < J; ++k)
      if (s.parents[k] == j) visit(k);
  };
  for (int j = 0; j < J; ++j)
    if (s.parents[j] < 0) visit(j);
  std::vector<int> inv(J);
  for (int i = 0; i < J; ++i) inv[order[i]] = i;
  Skeleton o;
  for (int i = 0; i < J; ++i) {
    o.names.push_back(s.names[order[i]]);
    o.parents.push_back(s.parents[order[i]] < 0 ? -1 : inv[s.parents[order[i]]]);
    o.offsets.push_back(s.offsets[order[i]]);
  }
  std::vector<Vec3> p(c.positions.size());
  std::vector<Quat> q(c.rotations.size());
  for (int f = 0; f < c.frames; ++f)
    for (int i = 0; i < J; ++i) {
      p[size_t(f) * J + i] = c.positions[size_t(f) * J + order[i]];
      q[size_t(f) * J + i] = c.rotations[size_t(f) * J + order[i]];
    }
  s = o;
  c.positions = p;
  c.rotations = q;
}

// Adds a joint (identity rotation, fixed offset) under `parent`; `adopt` children move under it.
inline void add_joint(Skeleton& s, Clip& c, const std::string& name, const std::string& parent, const Vec3& offset,
                      const std::vector<std::string>& adopt = {}) {
  const int J = s.size(), p = s.find(parent);
  s.names.push_back(name);
  s.parents.push_back(p);
  s.offsets.push_back(offset);
  for (const std::string& a : adopt) s.parents[s.find(a)] = J;
  std::vector<Vec3> pos;
  std::vector<Quat> rot;
  for (int f = 0; f < c.frames; ++f) {
    for (int j = 0; j < J; ++j) pos.push_back(c.positions[size_t(f) * J + j]), rot.push_back(c.rotations[size_t(f) * J + j]);
    pos.push_back(offset);
    rot.push_back(Quat::Identity());
  }
  c.positions = pos;
  c.rotations = rot;
  depth_first(s, c);
}

// Rotates each listed joint's rest frame by R (its children's offsets turn with it) and compensates the
// rotations, so every joint stays where it was in every frame: the same motion on another rest pose.
inline void change_rest_pose(Skeleton& s, Clip& c, const std::map<std::string, Quat>& frames) {
  const int J = s.size();
  std::vector<Quat> R(J, Quat::Identity());
  for (const auto& [name, q] : frames) R[s.find(name)] = q;
  for (int j = 1; j < J; ++j) s.offsets[j] = R[s.parents[j]] * s.offsets[j];
  for (int f = 0; f < c.frames; ++f)
    for (int j = 0; j < J; ++j) {
      const Quat parent = s.parents[j] < 0 ? Quat::Identity() : R[s.parents[j]];
      Quat& q = c.rotations[size_t(f) * J + j];
      q = (parent * q * R[j].conjugate()).normalized();
      if (j > 0) c.positions[size_t(f) * J + j] = s.offsets[j];
    }
}

}  // namespace mmrl::test
