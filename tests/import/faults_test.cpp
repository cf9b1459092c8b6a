// Faults of real capture files, each built into a small BVH file: what the importer repairs or cuts, and
// that the database built from the file keeps the clean file's contacts, foot skating and speeds.
#include <catch2/catch.hpp>

#include <algorithm>

#include "import_fixture.h"
#include "shared/bvh/motion_repair.h"

using namespace mmrl;
using namespace mmrl::test;

namespace {

struct Figures {
  double contacts = 0, skate = 0, max_foot_velocity = 0;  // mean contact ratio, m/s, feature |v| in m/s
};

Figures figures(const Database& db) {
  const DatabaseStats s = compute_database_stats(db);
  Figures f;
  f.contacts = 0.5 * (s.contact_ratio[0] + s.contact_ratio[1]);
  f.skate = s.contact_foot_speed;
  std::vector<float> raw(feature::kDims);
  for (int i = 0; i < db.frames; ++i) {
    std::copy(db.feature(i), db.feature(i) + feature::kDims, raw.begin());
    denormalize_features(db, raw.data());
    for (int at : {feature::kLeftFootVel, feature::kRightFootVel})
      f.max_foot_velocity = std::max<double>(f.max_foot_velocity, Vec3(raw[at], raw[at + 1], raw[at + 2]).norm());
  }
  return f;
}

struct Clean {
  std::filesystem::path dir = temp_dir("faults");
  std::string path = write_file(dir, "clean", walk_document());
  ImportedClip clip = import_bvh_file(path);
  Figures fig = figures(database_of(path));
  ~Clean() { std::filesystem::remove_all(dir); }
};
const Clean& clean() {
  static const Clean c;
  return c;
}

// The faulty file imports with plausible speeds, and its database keeps the clean one's figures.
ImportedClip check_file(const std::string& stem, const BvhDocument& d, const std::string& note) {
  const std::string path = write_file(clean().dir, stem, d);
  ImportedClip ic = import_bvh_file(path);
  INFO(stem);
  for (const std::string& n : ic.report.repairs) INFO("repair: " << n);
  CHECK(mentions(ic.report, note));
  const MotionSpeeds peak = peak_speeds(ic.skeleton, ic.clip);
  CHECK(peak.root < PlausibleMotion{}.root_speed);
  CHECK(peak.joint < PlausibleMotion{}.joint_speed);
  CHECK(ic.report.warnings.empty());
  const Figures f = figures(database_of(path)), c = clean().fig;
  CHECK(f.contacts == Approx(c.contacts).margin(0.02));
  CHECK(f.skate == Approx(c.skate).epsilon(0.10));
  CHECK(f.max_foot_velocity < 1.1 * c.max_foot_velocity);
  return ic;
}

// Root and every joint where the clean import has them (frames of the clean clip, after an index shift).
float max_pose_error(const ImportedClip& a, int shift = 0) {
  const ImportedClip& c = clean().clip;
  float e = 0;
  for (int f = 0; f < a.clip.frames; ++f) {
    std::vector<Vec3> p = world(a.skeleton, a.clip, f), q = world(c.skeleton, c.clip, f + shift);
    for (int j = 0; j < a.skeleton.size(); ++j) e = std::max(e, (p[j] - q[j]).norm());
  }
  return e;
}

}  // namespace

TEST_CASE("the clean walk needs no repair and sits on the ground", "[import][faults]") {
  const ImportedClip& c = clean().clip;
  CHECK(c.report.repairs.empty());
  CHECK(c.report.warnings.empty());
  CHECK(c.report.ground_shift == 0.0);
  CHECK(clean().fig.contacts > 0.4);
  CHECK(clean().fig.max_foot_velocity < 10.0);
}

TEST_CASE("a single-frame pop of a joint is interpolated", "[import][faults]") {
  BvhDocument d = walk_document();
  value(d, 200, channel(d, "LeftLeg", BvhChannel::Xrotation)) += 150;  // the knee flips for one frame
  const ImportedClip ic = check_file("pose_pop", d, "frame 200: pose popped");
  CHECK(ic.report.frames_interpolated == 1);
  CHECK(ic.clip.frames == clean().clip.clip.frames);
  CHECK(max_pose_error(ic) < 0.05f);  // the interpolated frame is close to the real one, the rest identical

  // Without repair, the pop's foot would reach the features at several times the clean peak.
  ImportOptions raw;
  raw.repair_motion = false;
  CHECK(figures(database_of(write_file(clean().dir, "pose_pop_raw", d), raw)).max_foot_velocity >
        2.0 * clean().fig.max_foot_velocity);
}

TEST_CASE("a single frame with a corrupt root height is repaired, and cannot set the ground", "[import][faults]") {
  BvhDocument d = walk_document();
  value(d, 250, channel(d, "Hips", BvhChannel::Yposition)) = 0;  // hips on the floor for one frame
  const ImportedClip ic = check_file("root_pop", d, "frame 250: root popped");
  CHECK(max_pose_error(ic) < 1e-3f);

  // Even unrepaired, that frame's sunken feet no longer set the clip's ground (its contacts stay).
  ImportOptions raw;
  raw.repair_motion = false;
  raw.ground = false;
  CHECK(figures(database_of(write_file(clean().dir, "root_pop_raw", d), raw)).contacts ==
        Approx(clean().fig.contacts).margin(0.02));
}

TEST_CASE("a run of corrupt root heights is put back", "[import][faults]") {
  BvhDocument d = walk_document();
  for (int f = 300; f < 360; ++f) value(d, f, channel(d, "Hips", BvhChannel::Yposition)) -= 40;
  const ImportedClip ic = check_file("root_run", d, "frames 300-359: root jumped");
  CHECK(max_pose_error(ic) < 5e-3f);  // the two replaced steps are their neighbours' median
}

TEST_CASE("a root teleport is stitched", "[import][faults]") {
  BvhDocument d = walk_document();
  const int x = channel(d, "Hips", BvhChannel::Xposition);
  for (int f = 420; f < d.frames; ++f) value(d, f, x) += 200;  // 2 m sideways in one frame, for good
  const ImportedClip ic = check_file("teleport", d, "frame 420: root teleported 2.00 m");
  CHECK(ic.report.root_jumps == 1);
  CHECK(max_pose_error(ic) < 0.02f);  // the replaced step is the mean of its neighbours
}

TEST_CASE("a whole take floating or sunk is put on the ground", "[import][faults]") {
  for (double lift : {60.0, -30.0}) {
    BvhDocument d = walk_document();
    const int y = channel(d, "Hips", BvhChannel::Yposition);
    for (int f = 0; f < d.frames; ++f) value(d, f, y) += lift;
    const ImportedClip ic = check_file(lift > 0 ? "floating" : "sunk", d, lift > 0 ? "above the floor" : "below the floor");
    CHECK(ic.report.ground_shift == Approx(-lift / 100).margin(0.03));
    CHECK(max_pose_error(ic) < 0.03f);  // the floor goes to y = 0; the clean take stood its toes 2 cm up
  }
}

TEST_CASE("a pose jump that stays cuts the clip to its longest plausible part", "[import][faults]") {
  BvhDocument d = walk_document();
  const int ch = channel(d, "Spine", BvhChannel::Yrotation);
  for (int f = 150; f < d.frames; ++f) value(d, f, ch) += 90;  // the torso turns 90 degrees in a frame, for good
  const std::string path = write_file(clean().dir, "pose_step", d);
  const ImportedClip ic = import_bvh_file(path);
  CHECK(mentions(ic.report, "frame 150: pose jumped"));
  CHECK(ic.report.frames_cut == 150);
  CHECK(ic.clip.frames == d.frames - 150);
  CHECK(peak_speeds(ic.skeleton, ic.clip).joint < PlausibleMotion{}.joint_speed);
}

TEST_CASE("pops on the first or last frame are cut", "[import][faults]") {
  BvhDocument d = walk_document();
  const int ch = channel(d, "LeftUpLeg", BvhChannel::Zrotation);
  value(d, 0, ch) += 120;
  value(d, d.frames - 1, ch) -= 120;
  const ImportedClip ic = import_bvh_file(write_file(clean().dir, "end_pops", d));
  CHECK(ic.report.frames_cut + ic.report.dropped_reference == 2);  // frame 0 may read as a reference pose
  CHECK(ic.clip.frames == clean().clip.clip.frames - 2);
  CHECK(max_pose_error(ic, 1) < 1e-3f);
}

TEST_CASE("every fault at once", "[import][faults]") {
  BvhDocument d = walk_document();
  const int y = channel(d, "Hips", BvhChannel::Yposition), x = channel(d, "Hips", BvhChannel::Xposition);
  for (int f = 0; f < d.frames; ++f) value(d, f, y) += 25;                        // floating take
  value(d, 120, channel(d, "RightLeg", BvhChannel::Xrotation)) -= 140;             // pose pop
  value(d, 121, channel(d, "RightLeg", BvhChannel::Xrotation)) -= 140;             // ... two frames long
  value(d, 250, y) = 0;                                                            // corrupt height frame
  for (int f = 420; f < d.frames; ++f) value(d, f, x) -= 150;                      // teleport
  const ImportedClip ic = check_file("all_faults", d, "frames 120-121: pose jumped");
  CHECK(mentions(ic.report, "root popped"));
  CHECK(mentions(ic.report, "teleported"));
  CHECK(mentions(ic.report, "above the floor"));
}
