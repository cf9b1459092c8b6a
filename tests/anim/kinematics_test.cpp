#include <catch2/catch.hpp>

#include "shared/anim/kinematics.h"
#include "shared/anim/quat.h"

using namespace mmrl;

namespace {
// root -> a -> b chain with unit bones along +Y, plus a side branch c off the root along +X.
Skeleton chain() {
  Skeleton s;
  s.names = {"root", "a", "b", "c"};
  s.parents = {-1, 0, 1, 0};
  s.offsets = {Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 1, 0), Vec3(2, 0, 0)};
  return s;
}
}  // namespace

TEST_CASE("forward kinematics composes parent transforms", "[anim][fk]") {
  Skeleton s = chain();
  const float h = 1.5707963f;
  std::vector<Vec3> lp = {Vec3(5, 0, 0), s.offsets[1], s.offsets[2], s.offsets[3]};
  // Root turned 90 degrees about Z (+Y -> -X), joint a a further 90 degrees about Z.
  std::vector<Quat> lq = {quat_from_angle_axis(h, Vec3::UnitZ()), quat_from_angle_axis(h, Vec3::UnitZ()),
                          Quat::Identity(), Quat::Identity()};
  std::vector<Vec3> wp(4);
  std::vector<Quat> wq(4);
  forward_kinematics(s, lp.data(), lq.data(), wp.data(), wq.data());
  CHECK((wp[0] - Vec3(5, 0, 0)).norm() < 1e-5f);
  CHECK((wp[1] - Vec3(4, 0, 0)).norm() < 1e-5f);   // a: one unit along -X
  CHECK((wp[2] - Vec3(4, -1, 0)).norm() < 1e-5f);  // b: a's +Y now points -Y
  CHECK((wp[3] - Vec3(5, 2, 0)).norm() < 1e-5f);   // c: +X turned to +Y
  CHECK(wq[2].angularDistance(quat_from_angle_axis(2 * h, Vec3::UnitZ())) < 1e-5f);
}

TEST_CASE("clip_world_pose reads the requested frame", "[anim][fk]") {
  Skeleton s = chain();
  Clip c;
  c.frames = 2;
  for (int f = 0; f < 2; ++f)
    for (int j = 0; j < 4; ++j) {
      c.positions.push_back(j == 0 ? Vec3(0, 0, float(f)) : s.offsets[j]);
      c.rotations.push_back(Quat::Identity());
    }
  std::vector<Vec3> wp(4);
  std::vector<Quat> wq(4);
  clip_world_pose(s, c, 1, wp.data(), wq.data());
  CHECK((wp[2] - Vec3(0, 2, 1)).norm() < 1e-6f);
  CHECK(s.find("b") == 2);
  CHECK(s.find("zz") == -1);
}
