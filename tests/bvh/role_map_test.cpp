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

namespace {

std::string joint_of(const Skeleton& s, int j) { return j < 0 ? "-" : s.names[j]; }

// A chain in the order given, each joint the child of the one before, except where a parent is named.
Skeleton tree(const std::vector<std::pair<std::string, std::string>>& joints) {
  Skeleton s;
  for (const auto& [name, parent] : joints) {
    s.names.push_back(name);
    s.parents.push_back(parent.empty() ? -1 : s.find(parent));
    s.offsets.push_back(Vec3(0, 0.1f, 0));
  }
  return s;
}

void check_upper_body(const Skeleton& s, const RoleMap& m, const std::vector<std::string>& expect) {
  const int got[] = {m.chest, m.neck, m.left_shoulder, m.left_arm, m.left_forearm, m.left_hand,
                     m.right_shoulder, m.right_arm, m.right_forearm, m.right_hand};
  REQUIRE(expect.size() == 10);
  for (int i = 0; i < 10; ++i) {
    INFO(role_names()[kFeatureRoleCount + i]);
    CHECK(joint_of(s, got[i]) == expect[i]);
  }
}

std::vector<std::pair<std::string, std::string>> legs(const std::string& hips, const std::vector<std::string>& l,
                                                      const std::vector<std::string>& r) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto* side : {&l, &r})
    for (size_t i = 0; i < side->size(); ++i) out.push_back({(*side)[i], i == 0 ? hips : (*side)[i - 1]});
  return out;
}

}  // namespace

TEST_CASE("upper-body roles: MotionBuilder/Mixamo arms with fingers, a neck and extra spine joints", "[bvh][roles]") {
  auto j = legs("mixamorig:Hips", {"mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:LeftToeBase"},
                {"mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:RightToeBase"});
  j.insert(j.begin(), {"mixamorig:Hips", ""});
  for (auto p : std::vector<std::pair<std::string, std::string>>{
           {"mixamorig:Spine", "mixamorig:Hips"}, {"mixamorig:Spine1", "mixamorig:Spine"},
           {"mixamorig:Spine2", "mixamorig:Spine1"}, {"mixamorig:Neck", "mixamorig:Spine2"},
           {"mixamorig:Head", "mixamorig:Neck"}, {"mixamorig:LeftEye", "mixamorig:Head"},
           {"mixamorig:LeftShoulder", "mixamorig:Spine2"}, {"mixamorig:LeftArm", "mixamorig:LeftShoulder"},
           {"mixamorig:LeftForeArm", "mixamorig:LeftArm"}, {"mixamorig:LeftHand", "mixamorig:LeftForeArm"},
           {"mixamorig:LeftHandIndex1", "mixamorig:LeftHand"}, {"mixamorig:LeftHandThumb1", "mixamorig:LeftHand"},
           {"mixamorig:RightShoulder", "mixamorig:Spine2"}, {"mixamorig:RightArm", "mixamorig:RightShoulder"},
           {"mixamorig:RightForeArm", "mixamorig:RightArm"}, {"mixamorig:RightHand", "mixamorig:RightForeArm"}})
    j.push_back(p);
  const Skeleton s = tree(j);
  const RoleMap m = find_roles(s);
  CHECK(joint_of(s, m.spine) == "mixamorig:Spine");
  check_upper_body(s, m, {"mixamorig:Spine2", "mixamorig:Neck", "mixamorig:LeftShoulder", "mixamorig:LeftArm",
                          "mixamorig:LeftForeArm", "mixamorig:LeftHand", "mixamorig:RightShoulder", "mixamorig:RightArm",
                          "mixamorig:RightForeArm", "mixamorig:RightHand"});
}

TEST_CASE("upper-body roles: 'Shoulder' is the upper arm when a collar holds it (assimp's Boxing_Toes rig)", "[bvh][roles]") {
  auto j = legs("Hips", {"LeftHip", "LeftKnee", "LeftAnkle", "LeftToes"}, {"RightHip", "RightKnee", "RightAnkle", "RightToes"});
  j.insert(j.begin(), {"Hips", ""});
  for (auto p : std::vector<std::pair<std::string, std::string>>{
           {"Ab", "Hips"}, {"Chest", "Ab"}, {"Neck", "Chest"}, {"Head", "Neck"}, {"LeftCollar", "Chest"},
           {"LeftShoulder", "LeftCollar"}, {"LeftElbow", "LeftShoulder"}, {"LeftWrist", "LeftElbow"},
           {"RightCollar", "Chest"}, {"RightShoulder", "RightCollar"}, {"RightElbow", "RightShoulder"},
           {"RightWrist", "RightElbow"}})
    j.push_back(p);
  const Skeleton s = tree(j);
  const RoleMap m = find_roles(s);
  CHECK(joint_of(s, m.left_upper_leg) == "LeftHip");
  CHECK(joint_of(s, m.spine) == "Chest");
  check_upper_body(s, m, {"Chest", "Neck", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist", "RightCollar",
                          "RightShoulder", "RightElbow", "RightWrist"});
}

TEST_CASE("upper-body roles: the cmu16 rig and the 3dsMax biped", "[bvh][roles]") {
  auto j = legs("pelvis", {"lfemur", "ltibia", "lfoot", "ltoes"}, {"rfemur", "rtibia", "rfoot", "rtoes"});
  j.insert(j.begin(), {"pelvis", ""});
  for (auto p : std::vector<std::pair<std::string, std::string>>{
           {"thorax", "pelvis"}, {"head", "thorax"}, {"lclavicle", "thorax"}, {"lhumerus", "lclavicle"},
           {"lradius", "lhumerus"}, {"lhand", "lradius"}, {"rclavicle", "thorax"}, {"rhumerus", "rclavicle"},
           {"rradius", "rhumerus"}, {"rhand", "rradius"}})
    j.push_back(p);
  const Skeleton s = tree(j);
  check_upper_body(s, find_roles(s), {"thorax", "-", "lclavicle", "lhumerus", "lradius", "lhand", "rclavicle",
                                      "rhumerus", "rradius", "rhand"});

  auto b = legs("Bip01 Pelvis", {"Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0"},
                {"Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0"});
  b.insert(b.begin(), {"Bip01 Pelvis", ""});
  for (auto p : std::vector<std::pair<std::string, std::string>>{
           {"Bip01 Spine", "Bip01 Pelvis"}, {"Bip01 Spine1", "Bip01 Spine"}, {"Bip01 Neck", "Bip01 Spine1"},
           {"Bip01 Head", "Bip01 Neck"}, {"Bip01 L Clavicle", "Bip01 Neck"}, {"Bip01 L UpperArm", "Bip01 L Clavicle"},
           {"Bip01 L Forearm", "Bip01 L UpperArm"}, {"Bip01 L Hand", "Bip01 L Forearm"},
           {"Bip01 R Clavicle", "Bip01 Neck"}, {"Bip01 R UpperArm", "Bip01 R Clavicle"},
           {"Bip01 R Forearm", "Bip01 R UpperArm"}, {"Bip01 R Hand", "Bip01 R Forearm"}})
    b.push_back(p);
  const Skeleton t = tree(b);
  // The biped hangs its clavicles off the neck: the chest is where neck and arms meet, the neck itself.
  check_upper_body(t, find_roles(t), {"Bip01 Neck", "Bip01 Neck", "Bip01 L Clavicle", "Bip01 L UpperArm",
                                      "Bip01 L Forearm", "Bip01 L Hand", "Bip01 R Clavicle", "Bip01 R UpperArm",
                                      "Bip01 R Forearm", "Bip01 R Hand"});
}
