#pragma once
// A small hand-built biped (metres, Y up, faces +Z, +X is its left) for importer and mirror tests.
#include <cmath>
#include <string>
#include <vector>

#include "shared/anim/quat.h"
#include "shared/anim/skeleton.h"

namespace mmrl::test {

inline Skeleton biped() {
  Skeleton s;
  auto add = [&](const char* name, int parent, Vec3 off) {
    s.names.push_back(name);
    s.parents.push_back(parent);
    s.offsets.push_back(off);
    return s.size() - 1;
  };
  int hips = add("Hips", -1, Vec3::Zero());
  int l = add("LeftUpLeg", hips, Vec3(0.1f, -0.05f, 0));
  l = add("LeftLeg", l, Vec3(0, -0.43f, 0));
  l = add("LeftFoot", l, Vec3(0, -0.42f, 0));
  add("LeftToeBase", l, Vec3(0, -0.05f, 0.12f));
  int r = add("RightUpLeg", hips, Vec3(-0.1f, -0.05f, 0));
  r = add("RightLeg", r, Vec3(0, -0.43f, 0));
  r = add("RightFoot", r, Vec3(0, -0.42f, 0));
  add("RightToeBase", r, Vec3(0, -0.05f, 0.12f));
  int sp = add("Spine", hips, Vec3(0, 0.1f, 0));
  sp = add("Spine1", sp, Vec3(0, 0.25f, 0));
  int neck = add("Neck", sp, Vec3(0, 0.2f, 0));
  add("Head", neck, Vec3(0, 0.1f, 0));
  int la = add("LeftArm", sp, Vec3(0.18f, 0.15f, 0));
  add("LeftForeArm", la, Vec3(0.28f, 0, 0));
  int ra = add("RightArm", sp, Vec3(-0.18f, 0.15f, 0));
  add("RightForeArm", ra, Vec3(-0.28f, 0, 0));
  return s;
}

// A walk-like clip: hips move along +Z with a bob and a slow turn; legs swing in opposition.
inline Clip biped_walk(const Skeleton& s, int frames, float fps) {
  Clip c;
  c.name = "walk";
  c.fps = fps;
  c.frames = frames;
  const int J = s.size();
  for (int f = 0; f < frames; ++f) {
    float t = f / fps, ph = 2.0f * 3.14159265f * 1.1f * t;
    for (int j = 0; j < J; ++j) {
      Vec3 p = s.offsets[j];
      Quat q = Quat::Identity();
      const std::string& n = s.names[j];
      if (j == 0) {
        p = Vec3(0.05f * std::sin(0.5f * ph), 0.95f + 0.02f * std::cos(2 * ph), 1.2f * t);
        q = quat_from_heading(0.3f * t) * quat_from_angle_axis(0.05f * std::sin(ph), Vec3::UnitZ());
      } else if (n == "LeftUpLeg" || n == "RightUpLeg") {
        float sgn = n[0] == 'L' ? 1.0f : -1.0f;
        q = quat_from_angle_axis(-0.5f * sgn * std::sin(ph), Vec3::UnitX());
      } else if (n == "LeftLeg" || n == "RightLeg") {
        float sgn = n[0] == 'L' ? 1.0f : -1.0f;
        q = quat_from_angle_axis(0.4f + 0.3f * sgn * std::cos(ph), Vec3::UnitX());
      } else if (n == "LeftArm" || n == "RightArm") {
        float sgn = n[0] == 'L' ? 1.0f : -1.0f;
        q = quat_from_angle_axis(-sgn * 1.2f, Vec3::UnitZ()) * quat_from_angle_axis(0.3f * sgn * std::sin(ph), Vec3::UnitX());
      } else if (n == "Spine1") {
        q = quat_from_angle_axis(0.1f * std::sin(ph), Vec3::UnitY());
      }
      c.positions.push_back(p);
      c.rotations.push_back(q.normalized());
    }
  }
  return c;
}

}  // namespace mmrl::test
