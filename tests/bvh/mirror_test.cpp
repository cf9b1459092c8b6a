#include <catch2/catch.hpp>

#include "biped.h"
#include "shared/anim/kinematics.h"
#include "shared/bvh/bvh_import.h"

using namespace mmrl;

namespace {

Skeleton named(const std::vector<std::string>& names) {
  Skeleton s;
  s.names = names;
  for (size_t j = 0; j < names.size(); ++j) {
    s.parents.push_back(j == 0 ? -1 : 0);
    s.offsets.push_back(Vec3::Zero());
  }
  return s;
}

std::vector<Vec3> world(const Skeleton& s, const Clip& c, int f) {
  std::vector<Vec3> p(s.size());
  std::vector<Quat> q(s.size());
  clip_world_pose(s, c, f, p.data(), q.data());
  return p;
}

}  // namespace

TEST_CASE("mirror partners are found by every left/right naming", "[bvh][mirror]") {
  Skeleton s = named({"Hips", "LeftUpLeg", "RightUpLeg", "lfemur", "rfemur", "Bip01 L Thigh", "Bip01 R Thigh",
                      "thigh_l", "thigh_r", "LHipJoint", "RHipJoint", "lowerback", "Head", "LeftOnly"});
  std::vector<int> m = mirror_map(s);
  auto partner = [&](const char* n) { return s.names[m[s.find(n)]]; };
  CHECK(partner("LeftUpLeg") == "RightUpLeg");
  CHECK(partner("RightUpLeg") == "LeftUpLeg");
  CHECK(partner("lfemur") == "rfemur");
  CHECK(partner("Bip01 R Thigh") == "Bip01 L Thigh");
  CHECK(partner("thigh_l") == "thigh_r");
  CHECK(partner("LHipJoint") == "RHipJoint");
  CHECK(partner("lowerback") == "lowerback");
  CHECK(partner("Hips") == "Hips");
  CHECK(partner("LeftOnly") == "LeftOnly");
}

TEST_CASE("mirroring twice is the identity and the biped is symmetric", "[bvh][mirror]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 40, 60.0f);
  CHECK(mirror_asymmetry(s) < 1e-6f);
  Clip twice = mirror_clip(s, mirror_clip(s, c));
  REQUIRE(twice.frames == c.frames);
  for (size_t i = 0; i < c.rotations.size(); ++i) {
    CHECK(twice.rotations[i].angularDistance(c.rotations[i]) < 1e-6f);
    CHECK((twice.positions[i] - c.positions[i]).norm() < 1e-6f);
  }
  // World pose of the mirror is the reflected world pose with sides swapped.
  Clip m = mirror_clip(s, c);
  std::vector<int> map = mirror_map(s);
  for (int f = 0; f < c.frames; f += 7) {
    std::vector<Vec3> a = world(s, c, f), b = world(s, m, f);
    for (int j = 0; j < s.size(); ++j) CHECK((b[j] - Vec3(-a[map[j]].x(), a[map[j]].y(), a[map[j]].z())).norm() < 1e-5f);
  }
  Skeleton lopsided = s;
  lopsided.offsets[s.find("LeftLeg")].y() -= 0.05f;
  CHECK(mirror_asymmetry(lopsided) == Approx(0.05f).margin(1e-5));
}

TEST_CASE("a left-foot-forward pose mirrors to right-foot-forward", "[bvh][mirror]") {
  Skeleton s = test::biped();
  const int J = s.size();
  Clip c;
  c.frames = 1;
  for (int j = 0; j < J; ++j) {
    c.positions.push_back(j == 0 ? Vec3(0, 0.95f, 0) : s.offsets[j]);
    c.rotations.push_back(Quat::Identity());
  }
  // Facing +Z: a negative rotation about +X swings the leg forward.
  c.rotations[s.find("LeftUpLeg")] = quat_from_angle_axis(-0.5f, Vec3::UnitX());
  c.rotations[s.find("RightUpLeg")] = quat_from_angle_axis(0.4f, Vec3::UnitX());
  const int lf = s.find("LeftFoot"), rf = s.find("RightFoot");
  std::vector<Vec3> a = world(s, c, 0);
  REQUIRE(a[lf].z() > 0.2f);
  REQUIRE(a[rf].z() < -0.2f);
  std::vector<Vec3> b = world(s, mirror_clip(s, c), 0);
  CHECK(b[rf].z() == Approx(a[lf].z()).margin(1e-5));
  CHECK(b[lf].z() == Approx(a[rf].z()).margin(1e-5));
  CHECK(b[lf].x() > 0.0f);  // the left foot stays on the left
  CHECK(b[rf].x() < 0.0f);
}

TEST_CASE("mirror_clip rejects a clip for another skeleton", "[bvh][mirror]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 3, 60.0f);
  c.rotations.pop_back();
  CHECK_THROWS_WITH(mirror_clip(s, c), Catch::Contains("does not match"));
}
