// Rigs the role map accepts, each built into a small BVH file from the same walk: feet that end in an End
// Site, eyes, fingers and extra spine and twist joints, other rest poses. Contacts are found on every one.
#include <catch2/catch.hpp>

#include "import_fixture.h"
#include "rig_edit.h"
#include "shared/anim/quat.h"
#include "shared/bvh/bvh_edit.h"
#include "shared/bvh/retarget.h"

using namespace mmrl;
using namespace mmrl::test;

namespace {

struct Base {
  std::filesystem::path dir = temp_dir("rigs");
  std::string path = write_file(dir, "clean", walk_document());
  ImportedClip clip = import_bvh_file(path);
  DatabaseStats stats = compute_database_stats(database_of(path));
  ~Base() { std::filesystem::remove_all(dir); }
};
const Base& base() {
  static const Base b;
  return b;
}

void check_contacts_like_base(const DatabaseStats& s, double tolerance) {
  for (int side = 0; side < 2; ++side) CHECK(s.contact_ratio[side] == Approx(base().stats.contact_ratio[side]).epsilon(tolerance));
  CHECK(s.contact_foot_speed == Approx(base().stats.contact_foot_speed).epsilon(tolerance));
}

// Every joint of `a` named in `b` is where b has it, every frame.
float max_shared_joint_error(const ImportedClip& a, const ImportedClip& b) {
  float e = 0;
  for (int f = 0; f < std::min(a.clip.frames, b.clip.frames); f += 7) {
    std::vector<Vec3> pa = world(a.skeleton, a.clip, f), pb = world(b.skeleton, b.clip, f);
    for (int j = 0; j < a.skeleton.size(); ++j)
      if (int k = b.skeleton.find(a.skeleton.names[j]); k >= 0) e = std::max(e, (pa[j] - pb[k]).norm());
  }
  return e;
}

// Writes a rig edited in metres as a centimetre BVH file and imports it.
ImportedClip write_rig(const std::string& stem, const Skeleton& s, const Clip& c) {
  return import_bvh_file(write_file(base().dir, stem, make_bvh_document(s, c, 100.0)));
}

}  // namespace

TEST_CASE("a foot that ends in an End Site without a toe joint keeps its tip as the toe contact point", "[import][rigs]") {
  const BvhDocument d = bvh_drop_joints(walk_document(), {"LeftToeBase", "RightToeBase"});
  const std::string path = write_file(base().dir, "end_site_feet", d);
  const ImportedClip ic = import_bvh_file(path);
  REQUIRE(ic.skeleton.find("LeftFoot_End") >= 0);
  CHECK(ic.roles.left_toe == ic.skeleton.find("LeftFoot_End"));
  CHECK(ic.roles.right_toe == ic.skeleton.find("RightFoot_End"));
  CHECK(mentions(ic.report, "its End Site is the toe contact point"));
  // The tip sits where the toe joint was (its rotation is gone: the toes no longer bend).
  CHECK(max_shared_joint_error(ic, base().clip) < 1e-4f);
  const Database db = database_of(path);
  check_contacts_like_base(compute_database_stats(db), 0.10);

  // Feet with neither a toe nor an End Site still get contacts, from the ankle alone.
  BvhDocument bare = d;
  bare.joints.erase(std::remove_if(bare.joints.begin(), bare.joints.end(),
                                   [](const BvhJoint& j) { return j.end_site && j.name.find("Foot") != std::string::npos; }),
                    bare.joints.end());
  for (size_t j = 0; j < bare.joints.size(); ++j)  // parents shift with the erased entries
    if (bare.joints[j].parent >= 0) {
      const std::string& parent_name = d.joints[bare.joints[j].parent].name;
      for (size_t k = 0; k < bare.joints.size(); ++k)
        if (bare.joints[k].name == parent_name) bare.joints[j].parent = static_cast<int>(k);
    }
  const std::string bare_path = write_file(base().dir, "ankle_only", bare);
  const ImportedClip ankle = import_bvh_file(bare_path);
  CHECK(ankle.roles.left_toe == ankle.roles.left_foot);
  const DatabaseStats s = compute_database_stats(database_of(bare_path));
  CHECK(s.contact_ratio[0] > 0.5 * base().stats.contact_ratio[0]);
  CHECK(s.contact_ratio[1] > 0.5 * base().stats.contact_ratio[1]);
  CHECK(s.contact_foot_speed < 0.05);  // the ankle alone slides more at heel-off, still a few cm/s
}

TEST_CASE("eyes, fingers, extra spine and twist joints change nothing the database sees", "[import][rigs]") {
  Skeleton s = base().clip.skeleton;
  Clip c = base().clip.clip;
  add_joint(s, c, "Spine3", "Spine2", Vec3::Zero(), {"Neck", "LeftShoulder", "RightShoulder"});
  add_joint(s, c, "LeftEye", "Head", Vec3(0.03f, 0.06f, 0.08f));
  add_joint(s, c, "RightEye", "Head", Vec3(-0.03f, 0.06f, 0.08f));
  for (const char* side : {"Left", "Right"}) {
    const std::string hand = std::string(side) + "Hand";
    const float x = side[0] == 'L' ? 1.0f : -1.0f;
    add_joint(s, c, hand + "Index1", hand, Vec3(x * 0.09f, 0, 0.02f));
    add_joint(s, c, hand + "Index2", hand + "Index1", Vec3(x * 0.04f, 0, 0));
    add_joint(s, c, hand + "Thumb1", hand, Vec3(x * 0.03f, 0, 0.04f));
    add_joint(s, c, std::string(side) + "UpLegRoll", std::string(side) + "UpLeg", Vec3::Zero(), {std::string(side) + "Leg"});
    add_joint(s, c, std::string(side) + "ToeBase_Tip", std::string(side) + "ToeBase", Vec3(0, 0, 0.05f));
  }
  const std::string path = write_file(base().dir, "extra_joints", make_bvh_document(s, c, 100.0));
  const ImportedClip ic = import_bvh_file(path);
  CHECK(ic.skeleton.size() == base().clip.skeleton.size() + 13);
  CHECK(ic.skeleton.names[ic.roles.chest] == "Spine3");  // now where the neck and arms branch off
  for (size_t i = 0; i < role_fields().size(); ++i) {
    if (role_fields()[i] == &RoleMap::chest) continue;
    INFO(role_names()[i]);
    const int a = ic.roles.*role_fields()[i], b = base().clip.roles.*role_fields()[i];
    CHECK((a < 0 ? std::string("-") : ic.skeleton.names[a]) == (b < 0 ? std::string("-") : base().clip.skeleton.names[b]));
  }
  CHECK(max_shared_joint_error(ic, base().clip) < 1e-4f);
  check_contacts_like_base(compute_database_stats(database_of(path)), 1e-3);
}

TEST_CASE("another rest pose: facing +X, arms down, legs apart - the same world motion and contacts", "[import][rigs]") {
  Skeleton s = base().clip.skeleton;
  Clip c = base().clip.clip;
  const Quat face_x = quat_from_angle_axis(1.5707963f, Vec3::UnitY());
  std::map<std::string, Quat> frames;
  for (const std::string& n : s.names) frames[n] = face_x;  // the whole character modelled facing +X
  for (const char* side : {"Left", "Right"}) {
    const float m = side[0] == 'L' ? 1.0f : -1.0f;
    const Quat down = face_x * quat_from_angle_axis(-m * 1.3f, Vec3::UnitZ());
    const Quat apart = face_x * quat_from_angle_axis(m * 0.26f, Vec3::UnitZ());
    for (const char* j : {"Arm", "ForeArm", "Hand"}) frames[std::string(side) + j] = down;
    for (const char* j : {"UpLeg", "Leg"}) frames[std::string(side) + j] = apart;
  }
  change_rest_pose(s, c, frames);
  const ImportedClip ic = write_rig("rest_pose", s, c);
  CHECK(ic.report.warnings.empty());
  CHECK(max_shared_joint_error(ic, base().clip) < 1e-3f);
  const std::string path = (base().dir / "rest_pose.bvh").string();
  check_contacts_like_base(compute_database_stats(database_of(path)), 0.01);

  // Retargeting it back onto the original rig gives the original motion: the rest poses are aligned.
  const Retargeter back(ic.skeleton, ic.roles, base().clip.skeleton, base().clip.roles);
  CHECK(back.scale() == Approx(1.0f).epsilon(1e-4));
  ImportedClip r = base().clip;
  r.clip = back.retarget(ic.clip);
  CHECK(max_shared_joint_error(r, base().clip) < 2e-3f);
}
