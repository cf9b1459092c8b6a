#include <catch2/catch.hpp>

#include "shared/bvh/role_map.h"

using namespace mmrl;

namespace {

Skeleton named(const std::vector<std::string>& names) {
  Skeleton s;
  s.names = names;
  for (size_t j = 0; j < names.size(); ++j) {
    s.parents.push_back(static_cast<int>(j) - 1);
    s.offsets.push_back(Vec3::Zero());
  }
  return s;
}

std::string role_joint(const Skeleton& s, int j) { return j < 0 ? "-" : s.names[j]; }

void check(const Skeleton& s, const RoleMap& m, const std::vector<std::string>& expect) {
  const int got[] = {m.hips, m.spine, m.head, m.left_upper_leg, m.left_knee, m.left_foot, m.left_toe,
                     m.right_upper_leg, m.right_knee, m.right_foot, m.right_toe};
  REQUIRE(expect.size() == 11);
  for (int i = 0; i < 11; ++i) {
    INFO(role_names()[i]);
    CHECK(role_joint(s, got[i]) == expect[i]);
  }
  CHECK(m.complete());
}

}  // namespace

TEST_CASE("roles of the CMU/cgspeed MotionBuilder rig", "[bvh][roles]") {
  Skeleton s = named({"Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RHipJoint",
                      "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "LowerBack", "Spine", "Spine1", "Neck",
                      "Neck1", "Head", "LeftShoulder", "LeftArm"});
  check(s, find_roles(s),
        {"Hips", "Spine", "Head", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg",
         "RightFoot", "RightToeBase"});
}

TEST_CASE("roles of the CMU 3dsMax biped", "[bvh][roles]") {
  Skeleton s = named({"Bip01", "Bip01 Pelvis", "Bip01 Spine", "Bip01 Spine1", "Bip01 Neck", "Bip01 Head",
                      "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0", "Bip01 R Thigh",
                      "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0", "Bip01 L UpperArm"});
  check(s, find_roles(s),
        {"Bip01 Pelvis", "Bip01 Spine", "Bip01 Head", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0",
         "Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0"});
}

TEST_CASE("roles of the 19-joint cmu16 rig", "[bvh][roles]") {
  Skeleton s = named({"pelvis", "lfemur", "ltibia", "lfoot", "ltoes", "rfemur", "rtibia", "rfoot", "rtoes", "thorax",
                      "head", "lclavicle", "lhumerus", "lradius", "lwrist", "rclavicle", "rhumerus", "rradius",
                      "rwrist"});
  check(s, find_roles(s),
        {"pelvis", "thorax", "head", "lfemur", "ltibia", "lfoot", "ltoes", "rfemur", "rtibia", "rfoot", "rtoes"});
}

TEST_CASE("roles of LaFAN1 and 100STYLE", "[bvh][roles]") {
  Skeleton lafan = named({"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe", "RightUpLeg", "RightLeg", "RightFoot",
                          "RightToe", "Spine", "Spine1", "Spine2", "Neck", "Head", "LeftShoulder", "LeftArm"});
  check(lafan, find_roles(lafan),
        {"Hips", "Spine", "Head", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe", "RightUpLeg", "RightLeg", "RightFoot",
         "RightToe"});
  Skeleton style = named({"Hips", "Chest", "Chest2", "Chest3", "Chest4", "Neck", "Head", "LeftCollar", "LeftShoulder",
                          "LeftElbow", "LeftWrist", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RightHip",
                          "RightKnee", "RightAnkle", "RightToe"});
  check(style, find_roles(style),
        {"Hips", "Chest", "Head", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RightHip", "RightKnee", "RightAnkle",
         "RightToe"});
}

TEST_CASE("a JSON override names roles the patterns miss", "[bvh][roles]") {
  Skeleton s = named({"root_j", "torso_a", "skull", "thigh_L", "shinbone_L", "foot_L", "thigh_R", "shinbone_R",
                      "foot_R"});
  RoleMap partial = match_roles(s);
  CHECK(!partial.complete());
  CHECK_THAT(partial.missing(), Catch::Contains("hips") && Catch::Contains("left_knee"));
  CHECK_THROWS_WITH(find_roles(s), Catch::Contains("hips") && Catch::Contains("override"));
  RoleMap m = find_roles(s, R"({"hips": "root_j", "spine":"torso_a", "head" : "skull",
                               "left_knee": "shinbone_L", "right_knee": "shinbone_R"})");
  // Unnamed toes fall back to the feet; "_L"/"_R" suffixes were found by pattern.
  check(s, m, {"root_j", "torso_a", "skull", "thigh_L", "shinbone_L", "foot_L", "foot_L", "thigh_R", "shinbone_R",
               "foot_R", "foot_R"});
}

TEST_CASE("bad overrides give clear errors", "[bvh][roles]") {
  Skeleton s = named({"Hips", "LeftUpLeg"});
  CHECK_THROWS_WITH(match_roles(s, R"({"hip": "Hips"})"), Catch::Contains("unknown role 'hip'") &&
                                                              Catch::Contains("left_upper_leg"));
  CHECK_THROWS_WITH(match_roles(s, R"({"hips": "Pelvis"})"), Catch::Contains("'Pelvis', which is not in the skeleton"));
  CHECK_THROWS_WITH(match_roles(s, R"({"hips": 3})"), Catch::Contains("expected a string"));
  CHECK_THROWS_WITH(match_roles(s, R"({"hips": "Hips")"), Catch::Contains("expected ',' or '}'"));
  CHECK_THROWS_WITH(match_roles(s, R"(["Hips"])"), Catch::Contains("expected '{'"));
  CHECK_THROWS_WITH(match_roles(s, R"({"hips": "Hips"} x)"), Catch::Contains("end of text"));
  CHECK_NOTHROW(match_roles(s, "{}"));
}
