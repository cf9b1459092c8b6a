#pragma once
// Small hand-built motions for the database tests: a hips + two 3-bone legs + spine/head rig.
#include <cmath>
#include <functional>

#include "shared/anim/quat.h"
#include "shared/anim/skeleton.h"
#include "shared/bvh/role_map.h"

namespace mmrl::test {

// Joints: 0 Hips, 1 LeftUpLeg, 2 LeftLeg, 3 LeftFoot, 4 LeftToeBase, 5..8 right, 9 Spine, 10 Head.
// Legs hang straight: foot 0.05 m above the ground, toe on it, 0.1 m ahead of the foot, hips at 0.9 m.
inline Skeleton leg_skeleton() {
  Skeleton s;
  s.names = {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg", "RightFoot",
             "RightToeBase", "Spine", "Head"};
  s.parents = {-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9};
  s.offsets = {Vec3(0, 0, 0),     Vec3(0.1f, 0, 0),     Vec3(0, -0.45f, 0),  Vec3(0, -0.4f, 0),
               Vec3(0, -0.05f, 0.1f), Vec3(-0.1f, 0, 0), Vec3(0, -0.45f, 0), Vec3(0, -0.4f, 0),
               Vec3(0, -0.05f, 0.1f), Vec3(0, 0.1f, 0),  Vec3(0, 0.5f, 0)};
  return s;
}

inline RoleMap leg_roles() {
  RoleMap r;
  r.hips = 0, r.spine = 9, r.head = 10;
  r.left_upper_leg = 1, r.left_knee = 2, r.left_foot = 3, r.left_toe = 4;
  r.right_upper_leg = 5, r.right_knee = 6, r.right_foot = 7, r.right_toe = 8;
  return r;
}

// A clip at 60 fps: pose(f, positions, rotations) fills the local pose (preset to rest + identity).
inline Clip make_clip(const Skeleton& s, const std::string& name, int frames,
                      const std::function<void(int, Vec3*, Quat*)>& pose) {
  Clip c;
  c.name = name;
  c.fps = 60.0f;
  c.frames = frames;
  const int J = s.size();
  c.positions.resize(static_cast<size_t>(frames) * J);
  c.rotations.resize(static_cast<size_t>(frames) * J);
  for (int f = 0; f < frames; ++f) {
    Vec3* P = &c.positions[static_cast<size_t>(f) * J];
    Quat* R = &c.rotations[static_cast<size_t>(f) * J];
    for (int j = 0; j < J; ++j) P[j] = s.offsets[j], R[j] = Quat::Identity();
    pose(f, P, R);
  }
  return c;
}

// Walks straight at `speed` m/s from `start` heading `yaw` (0 = +Z), legs rigid.
inline Clip straight_walk(const Skeleton& s, int frames, float speed, float yaw, const Vec3& start = Vec3::Zero()) {
  const Quat q = quat_from_heading(yaw);
  return make_clip(s, "straight", frames, [&](int f, Vec3* P, Quat* R) {
    P[0] = start + q * Vec3(0, 0, speed * f / 60.0f) + Vec3(0, 0.9f, 0);
    R[0] = q;
  });
}

// Varied walk: speed and yaw rate change over time and the legs swing (every feature block varies).
inline Clip varied_walk(const Skeleton& s, int frames, float phase = 0.0f) {
  Vec3 p(0, 0.9f, 0);
  float yaw = phase;
  return make_clip(s, "varied", frames, [&, p, yaw](int f, Vec3* P, Quat* R) mutable {
    const float t = f / 60.0f;
    const float speed = 1.2f + 0.5f * std::sin(0.7f * t + phase);
    const float yaw_rate = 0.8f * std::sin(0.45f * t + 2.0f * phase);
    const Quat q = quat_from_heading(yaw);
    P[0] = p;
    R[0] = q;
    const float swing = 0.4f * std::sin(2.0f * float(M_PI) * 0.9f * t);
    R[1] = quat_from_angle_axis(swing, Vec3::UnitX());
    R[5] = quat_from_angle_axis(-swing, Vec3::UnitX());
    R[2] = quat_from_angle_axis(0.3f * (1.0f + std::sin(2.0f * float(M_PI) * 0.9f * t)), Vec3::UnitX());
    p += q * Vec3(0, 0, speed / 60.0f);
    yaw += yaw_rate / 60.0f;
  });
}

}  // namespace mmrl::test
