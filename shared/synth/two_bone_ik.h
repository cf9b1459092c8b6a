#pragma once
// Analytic two-bone IK for a leg whose rest bones point down (-Y) with the knee hinge along +X.
#include "shared/synth/math_util.h"

namespace mmrl::synth {

// World rotations of the upper and lower bone so the end reaches `target` (clamped to reach) with
// the knee bending toward `pole`.
inline void two_bone_ik(const V3& root, const V3& target, const V3& pole, double upper, double lower, Q& upper_rot,
                        Q& lower_rot) {
  V3 d = target - root;
  double dist = d.norm();
  const V3 dir = dist > 1e-9 ? V3(d / dist) : V3(0.0, -1.0, 0.0);
  dist = std::max(std::abs(upper - lower) + 1e-4, std::min((upper + lower) * 0.9999, dist));
  V3 n = pole - dir * pole.dot(dir);
  if (n.norm() < 1e-6) n = dir.unitOrthogonal();
  n.normalize();
  const double a = (upper * upper - lower * lower + dist * dist) / (2.0 * dist);
  const double h = std::sqrt(std::max(0.0, upper * upper - a * a));
  const V3 knee = root + dir * a + n * h;
  const V3 end = root + dir * dist;
  const V3 x = n.cross(dir).normalized();
  auto frame = [&](const V3& from, const V3& to) {
    const V3 y = (from - to).normalized();  // bone points along local -Y
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = x.cross(y);
    return Q(m);
  };
  upper_rot = frame(root, knee);
  lower_rot = frame(knee, end);
}

}  // namespace mmrl::synth
