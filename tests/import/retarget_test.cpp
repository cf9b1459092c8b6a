// Retargeting: clips from other rigs onto one skeleton, and one database from several sources.
#include <catch2/catch.hpp>

#include <array>

#include "import_fixture.h"
#include "rig_edit.h"
#include "shared/anim/quat.h"
#include "shared/bvh/retarget.h"
#include "shared/db/source_stats.h"

using namespace mmrl;
using namespace mmrl::test;

namespace {

const ImportedClip& walk() {
  static const ImportedClip w = import_bvh(walk_document(), "walk");
  return w;
}

// The 19-joint cmu16 rig (metres): hip joints beside the pelvis, no neck, arms hanging, flat feet.
Skeleton cmu16_rig() {
  Skeleton s;
  auto add = [&](const char* n, const char* parent, float x, float y, float z) {
    s.names.push_back(n);
    s.parents.push_back(parent ? s.find(parent) : -1);
    s.offsets.push_back(Vec3(x, y, z));
  };
  add("pelvis", nullptr, 0, 0, 0);
  for (int side = 0; side < 2; ++side) {
    const float m = side == 0 ? 1.0f : -1.0f;
    const std::string p = side == 0 ? "l" : "r";
    add((p + "femur").c_str(), "pelvis", m * 0.11446f, 0, 0);
    add((p + "tibia").c_str(), (p + "femur").c_str(), 0, -0.420304f, 0);
    add((p + "foot").c_str(), (p + "tibia").c_str(), 0, -0.399302f, 0);
    add((p + "toes").c_str(), (p + "foot").c_str(), 0, 0, 0.117758f);
  }
  add("thorax", "pelvis", 0, 0.112556f, -0.05f);
  add("head", "thorax", 0, 0.437993f, 0);
  for (int side = 0; side < 2; ++side) {
    const float m = side == 0 ? 1.0f : -1.0f;
    const std::string p = side == 0 ? "l" : "r";
    add((p + "clavicle").c_str(), "thorax", 0, 0.39863f, 0);
    add((p + "humerus").c_str(), (p + "clavicle").c_str(), m * 0.173806f, 0.049583f, 0);
    add((p + "radius").c_str(), (p + "humerus").c_str(), 0, -0.275613f, 0);
    add((p + "hand").c_str(), (p + "radius").c_str(), 0, -0.26933f, 0);
  }
  return s;
}

DatabaseStats stats_of(const Skeleton& s, const RoleMap& r, const Clip& c) {
  Motion m;
  m.skeleton = s;
  m.clips = {c};
  DatabaseBuildOptions o;
  o.mirror = false;
  return compute_database_stats(build_database(m, r, o));
}

float max_error(const Skeleton& a, const Clip& ca, const Skeleton& b, const Clip& cb, float scale_b = 1.0f) {
  float e = 0;
  for (int f = 0; f < ca.frames; f += 5) {
    std::vector<Vec3> pa = world(a, ca, f), pb = world(b, cb, f);
    for (int j = 0; j < a.size(); ++j) e = std::max(e, (pa[j] * scale_b - pb[j]).norm());
  }
  return e;
}

}  // namespace

TEST_CASE("retargeting onto the same rig changes nothing", "[import][retarget]") {
  const ImportedClip& w = walk();
  CHECK(same_rig(w.skeleton, w.skeleton));
  const Retargeter r(w.skeleton, w.roles, w.skeleton, w.roles);
  CHECK(r.mapped_joints() == w.skeleton.size());
  CHECK(r.scale() == 1.0f);
  CHECK(max_error(w.skeleton, w.clip, w.skeleton, r.retarget(w.clip)) < 1e-4f);
}

TEST_CASE("a rig 15% larger gets the same motion 15% larger: contacts kept, skating scaled", "[import][retarget]") {
  const ImportedClip& w = walk();
  Skeleton big = w.skeleton;
  for (Vec3& o : big.offsets) o *= 1.15f;
  CHECK_FALSE(same_rig(w.skeleton, big));
  const Retargeter r(w.skeleton, w.roles, big, w.roles);
  CHECK(r.scale() == Approx(1.15f).epsilon(1e-4));
  const Clip c = r.retarget(w.clip);
  CHECK(max_error(w.skeleton, w.clip, big, c, 1.15f) < 1e-3f);
  const DatabaseStats a = stats_of(w.skeleton, w.roles, w.clip), b = stats_of(big, w.roles, c);
  for (int side = 0; side < 2; ++side) CHECK(b.contact_ratio[side] == Approx(a.contact_ratio[side]).epsilon(0.02));
  // The synthesizer's planted feet barely move (mm/s): compare within 10% or 2 mm/s.
  CHECK(b.contact_foot_speed == Approx(1.15 * a.contact_foot_speed).epsilon(0.10).margin(0.002));
}

TEST_CASE("another hierarchy, proportions and rest pose: the cmu16 rig keeps the walk's contacts and skating",
          "[import][retarget]") {
  const ImportedClip& w = walk();
  const Skeleton target = cmu16_rig();
  const RoleMap roles = find_roles(target);
  CHECK(roles.left_arm == target.find("lhumerus"));
  CHECK(roles.chest == target.find("thorax"));
  const Retargeter r(w.skeleton, w.roles, target, roles);
  CHECK(r.mapped_joints() == 19);  // every cmu16 joint has a counterpart in the synthesizer's rig
  const Clip c = r.retarget(w.clip);
  const DatabaseStats a = stats_of(w.skeleton, w.roles, w.clip), b = stats_of(target, roles, c);
  INFO("source contacts " << a.contact_ratio[0] << "/" << a.contact_ratio[1] << " skate " << a.contact_foot_speed
                          << "; retargeted " << b.contact_ratio[0] << "/" << b.contact_ratio[1] << " skate "
                          << b.contact_foot_speed << ", scale " << r.scale());
  for (int side = 0; side < 2; ++side) CHECK(b.contact_ratio[side] == Approx(a.contact_ratio[side]).epsilon(0.10));
  // The synthesizer's planted feet barely move (6 mm/s); a foot 18% shorter than the legs' scale cannot keep
  // both its ankle and its toe where the source's are while the heel lifts: under 1 cm/s more.
  CHECK(b.contact_foot_speed < r.scale() * a.contact_foot_speed + 0.01);
  // Without the legs' IK, the other proportions would slide the planted feet more.
  const Retargeter no_ik(w.skeleton, w.roles, target, roles, false);
  CHECK(stats_of(target, roles, no_ik.retarget(w.clip)).contact_foot_speed > 1.5 * b.contact_foot_speed);
  // The ankles are where the source's are, scaled; the feet point the same way.
  float ankle = 0, foot = 0;
  for (int f = 0; f < c.frames; f += 3) {
    std::vector<Vec3> ps = world(w.skeleton, w.clip, f), pt = world(target, c, f);
    for (auto [sf, st, tf, tt] : {std::array<int, 4>{w.roles.left_foot, w.roles.left_toe, roles.left_foot, roles.left_toe},
                                  std::array<int, 4>{w.roles.right_foot, w.roles.right_toe, roles.right_foot, roles.right_toe}}) {
      ankle = std::max(ankle, (r.scale() * ps[sf] - pt[tf]).norm());
      foot = std::max(foot, ((ps[st] - ps[sf]).normalized() - (pt[tt] - pt[tf]).normalized()).norm());
    }
  }
  CHECK(ankle < 1e-3f);
  CHECK(foot < 1e-3f);
}

TEST_CASE("one database from two folders of different rigs: one skeleton, figures per source", "[import][retarget]") {
  const auto dir = temp_dir("two_sources");
  SynthOptions so;
  so.seed = 4;
  so.minutes = 1.4;
  so.clip_seconds = 10;
  const auto clips = synthesize_locomotion(so);
  const Skeleton target = cmu16_rig();
  const RoleMap roles = find_roles(target);
  std::filesystem::create_directories(dir / "synthrig");
  std::filesystem::create_directories(dir / "cmu16rig");
  REQUIRE(clips.size() >= 8);
  for (size_t i = 0; i < 4; ++i) {
    write_file(dir / "synthrig", clips[i].name, clips[i].bvh);
    // The next clips on the cmu16 rig, in centimetres, Z up: another source entirely.
    ImportedClip ic = import_bvh(clips[i + 4].bvh, clips[i + 4].name);
    Clip c = Retargeter(ic.skeleton, ic.roles, target, roles).retarget(ic.clip);
    Skeleton zs = target;
    const Quat yz = quat_from_angle_axis(1.5707963f, Vec3::UnitX());
    for (Vec3& o : zs.offsets) o = yz * o;
    for (Vec3& p : c.positions) p = yz * p;
    for (Quat& q : c.rotations) q = (yz * q * yz.conjugate()).normalized();
    write_file(dir / "cmu16rig", c.name, make_bvh_document(zs, c, 100.0));
  }
  std::vector<std::string> log;
  DatabaseBuildOptions o;
  const Database both = build_database_from_bvh({(dir / "cmu16rig").string(), (dir / "synthrig").string()}, {}, o, {}, &log);
  CHECK(both.skeleton.size() == 20);  // the first source's rig (cmu16) plus the simulation root
  CHECK(both.skeleton.names[1] == "pelvis");
  REQUIRE(both.provenance.size() == both.clip_names.size());
  CHECK(both.provenance[0].source == "cmu16rig");
  CHECK(both.provenance[4].source == "synthrig");
  bool said = false;
  for (const std::string& n : both.provenance[4].notes) said |= n.find("retargeted from its 22-joint rig") != std::string::npos;
  CHECK(said);
  CHECK_FALSE(log.empty());
  const auto per = compute_source_stats(both);
  REQUIRE(per.size() == 2);
  // Each source built alone (on its own rig) against the same source inside the combined database.
  for (const SourceStats& s : per) {
    const auto alone = compute_source_stats(build_database_from_bvh({(dir / s.source).string()}, {}, o));
    REQUIRE(alone.size() == 1);
    INFO(s.source << ": contacts " << s.contact_ratio[0] << "/" << s.contact_ratio[1] << " vs alone "
                  << alone[0].contact_ratio[0] << "/" << alone[0].contact_ratio[1] << "; skate " << s.contact_foot_speed
                  << " vs " << alone[0].contact_foot_speed);
    for (int side = 0; side < 2; ++side) CHECK(s.contact_ratio[side] == Approx(alone[0].contact_ratio[side]).epsilon(0.10));
    CHECK(s.contact_foot_speed < 1.1 * alone[0].contact_foot_speed + 0.01);  // as above: mm/s on synthesized feet
    CHECK(s.frames == alone[0].frames);
  }
  // Saved and loaded, the provenance and the upper-body roles come back; the id does not depend on them.
  const std::vector<uint8_t> bytes = serialize_database(both);
  const Database back = deserialize_database(bytes.data(), bytes.size());
  CHECK(back.id == both.id);
  CHECK(back.provenance.size() == both.provenance.size());
  CHECK(back.provenance[4].notes == both.provenance[4].notes);
  CHECK(back.roles.left_hand == both.roles.left_hand);
  CHECK(back.roles.left_hand == both.skeleton.find("lhand"));
  std::filesystem::remove_all(dir);
}
