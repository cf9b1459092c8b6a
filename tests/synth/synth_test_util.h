#pragma once
// Test helpers: a synthesized BvhDocument -> world joint positions (metres) via forward_kinematics,
// decoding the channels independently of the synthesizer (rotations compose in channel order).
#include <cmath>
#include <string>
#include <vector>

#include "shared/anim/kinematics.h"
#include "shared/synth/synthesizer.h"

namespace mmrl::test {

struct WorldTrack {
  Skeleton skeleton;  // End Sites dropped, metres
  int frames = 0;
  std::vector<Vec3> world;  // frames * joints
  const Vec3& at(int f, int j) const { return world[static_cast<size_t>(f) * skeleton.size() + j]; }
  int joint(const std::string& name) const { return skeleton.find(name); }
};

inline WorldTrack world_track(const BvhDocument& doc, double scale = 1.0 / kSynthBvhScale) {
  WorldTrack t;
  std::vector<int> index, kept(doc.joints.size(), -1);
  for (size_t j = 0; j < doc.joints.size(); ++j) {
    const BvhJoint& b = doc.joints[j];
    if (b.end_site) continue;
    kept[j] = t.skeleton.size();
    index.push_back(static_cast<int>(j));
    t.skeleton.names.push_back(b.name);
    t.skeleton.parents.push_back(b.parent < 0 ? -1 : kept[b.parent]);
    t.skeleton.offsets.push_back((b.offset * scale).cast<float>());
  }
  const int J = t.skeleton.size();
  t.frames = doc.frames;
  t.world.resize(static_cast<size_t>(doc.frames) * J);
  std::vector<Vec3> lp(J), wp(J);
  std::vector<Quat> lr(J), wr(J);
  for (int f = 0; f < doc.frames; ++f) {
    for (int j = 0; j < J; ++j) {
      const BvhJoint& b = doc.joints[index[j]];
      Eigen::Vector3d p = b.offset * scale;
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      for (size_t c = 0; c < b.channels.size(); ++c) {
        const double v = doc.value(f, b.channel_offset + static_cast<int>(c));
        switch (b.channels[c]) {
          case BvhChannel::Xposition: p.x() = v * scale; break;
          case BvhChannel::Yposition: p.y() = v * scale; break;
          case BvhChannel::Zposition: p.z() = v * scale; break;
          case BvhChannel::Xrotation: q = q * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::UnitX()); break;
          case BvhChannel::Yrotation: q = q * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::UnitY()); break;
          case BvhChannel::Zrotation: q = q * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::UnitZ()); break;
        }
      }
      lp[j] = p.cast<float>();
      lr[j] = q.normalized().cast<float>();
    }
    forward_kinematics(t.skeleton, lp.data(), lr.data(), wp.data(), wr.data());
    for (int j = 0; j < J; ++j) t.world[static_cast<size_t>(f) * J + j] = wp[j];
  }
  return t;
}

// Heading (radians, atan2(x, z) of the forward direction) of the hips, from the hip joints' line.
inline double hips_heading(const WorldTrack& t, int f) {
  const Vec3 across = t.at(f, t.joint("LeftUpLeg")) - t.at(f, t.joint("RightUpLeg"));  // points left
  // forward = up x left... left = (cos y, 0, -sin y) -> yaw = atan2(-left.z, left.x)
  return std::atan2(-across.z(), across.x());
}

inline double angle_diff(double a, double b) {
  double d = a - b;
  while (d > M_PI) d -= 2 * M_PI;
  while (d < -M_PI) d += 2 * M_PI;
  return d;
}

}  // namespace mmrl::test
