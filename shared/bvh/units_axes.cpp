#include "shared/bvh/units_axes.h"

#include <cmath>
#include <vector>

#include "shared/anim/kinematics.h"
#include "shared/anim/quat.h"

namespace mmrl {

namespace {

// Sum of bone lengths from `top` down to `bottom`; 0 when `top` is not an ancestor of `bottom`.
double chain_length(const Skeleton& s, int top, int bottom) {
  if (top < 0 || bottom < 0) return 0.0;
  double len = 0.0;
  for (int j = bottom; j != top; j = s.parents[j]) {
    if (j < 0) return 0.0;
    len += s.offsets[j].cast<double>().norm();
  }
  return len;
}

}  // namespace

double leg_length(const Skeleton& skeleton, const RoleMap& roles) {
  double l = chain_length(skeleton, roles.left_upper_leg, roles.left_foot);
  double r = chain_length(skeleton, roles.right_upper_leg, roles.right_foot);
  if (l > 0 && r > 0) return 0.5 * (l + r);
  return l > 0 ? l : r;
}

UnitGuess infer_unit(double leg) {
  static const std::pair<double, const char*> units[] = {
      {1.0, "metres"}, {0.01, "centimetres"}, {0.001, "millimetres"}, {0.0254, "inches"}, {0.056444, "CMU units"}};
  UnitGuess best;
  double best_err = 1e30;
  for (auto [scale, name] : units) {
    double err = std::abs(std::log(leg * scale / 0.87));
    if (err < best_err) {
      best_err = err;
      best.scale = scale;
      best.unit = name;
      best.leg_metres = leg * scale;
    }
  }
  return best;
}

UpAxis infer_up_axis(const Skeleton& skeleton, const RoleMap& roles, bool* confident) {
  const int J = skeleton.size();
  std::vector<Vec3> pos(J), wp(J);
  std::vector<Quat> rot(J, Quat::Identity()), wr(J);
  for (int j = 0; j < J; ++j) pos[j] = skeleton.offsets[j];
  forward_kinematics(skeleton, pos.data(), rot.data(), wp.data(), wr.data());
  Vec3 up = Vec3::Zero();
  auto add = [&](int from, int to) {
    if (from < 0 || to < 0) return;
    Vec3 d = wp[to] - wp[from];
    if (d.norm() > 1e-9f) up += d.normalized();
  };
  add(roles.hips, roles.head);
  add(roles.left_foot, roles.left_upper_leg);
  add(roles.right_foot, roles.right_upper_leg);
  const float n = up.norm();
  bool sure = n > 1e-6f;
  UpAxis axis = UpAxis::Y;
  if (sure) {
    up /= n;
    if (up.z() > 0.7f) axis = UpAxis::Z;
    else if (up.y() <= 0.7f) sure = false;
  }
  if (confident) *confident = sure;
  return axis;
}

Quat z_up_to_y_up() { return quat_from_angle_axis(-1.5707963267948966f, Vec3::UnitX()); }

}  // namespace mmrl
