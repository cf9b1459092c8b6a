#include <catch2/catch.hpp>

#include "biped.h"
#include "shared/anim/kinematics.h"
#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/bvh/resample.h"

using namespace mmrl;

namespace {

std::vector<Vec3> world(const Skeleton& s, const Clip& c, int f) {
  std::vector<Vec3> p(s.size());
  std::vector<Quat> q(s.size());
  clip_world_pose(s, c, f, p.data(), q.data());
  return p;
}

// The same motion as a Z-up file: every transform conjugated by the Y-up -> Z-up rotation (x,y,z) -> (x,-z,y).
void to_z_up(Skeleton& s, Clip& c) {
  Quat yz = quat_from_angle_axis(1.5707963f, Vec3::UnitX());
  for (Vec3& o : s.offsets) o = yz * o;
  for (Vec3& p : c.positions) p = yz * p;
  for (Quat& q : c.rotations) q = (yz * q * yz.conjugate()).normalized();
}

ImportOptions keep_rate() {
  ImportOptions o;
  o.target_fps = 0;
  return o;
}

}  // namespace

TEST_CASE("resampling 30 -> 60 fps doubles the frames and slerps the midpoints", "[bvh][import][resample]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 31, 30.0f);
  const int J = s.size();
  Clip r = resample_clip(c, J, 60.0);
  REQUIRE(r.frames == 61);
  CHECK(r.fps == 60.0f);
  for (int f = 0; f + 1 < c.frames; ++f)
    for (int j = 0; j < J; ++j) {
      CHECK(r.rotation(2 * f, j, J).angularDistance(c.rotation(f, j, J)) < 1e-6f);
      Quat mid = c.rotation(f, j, J).slerp(0.5f, c.rotation(f + 1, j, J));
      CHECK(r.rotation(2 * f + 1, j, J).angularDistance(mid) < 1e-4f);
      Vec3 pm = 0.5f * (c.position(f, j, J) + c.position(f + 1, j, J));
      CHECK((r.position(2 * f + 1, j, J) - pm).norm() < 1e-6f);
    }
  // 120 -> 60 keeps every other frame.
  Clip fast = test::biped_walk(s, 41, 120.0f);
  Clip half = resample_clip(fast, J, 60.0);
  REQUIRE(half.frames == 21);
  for (int f = 0; f < half.frames; ++f) CHECK((half.position(f, 0, J) - fast.position(2 * f, 0, J)).norm() < 1e-6f);
  CHECK_THROWS(resample_clip(fast, J, 0.0));
}

TEST_CASE("import resamples a 30 fps file to 60 fps", "[bvh][import][resample]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 30, 30.0f);
  ImportedClip ic = import_bvh(parse_bvh(write_bvh(make_bvh_document(s, c))), "walk");
  CHECK(ic.clip.fps == 60.0f);
  CHECK(ic.clip.frames == 59);
  CHECK(ic.report.frames_in == 30);
  CHECK(ic.report.frames_out == 59);
  CHECK(ic.clip.name == "walk");
  CHECK(ic.report.dropped_reference == 0);
  CHECK(ic.report.dropped_broken == 0);
}

TEST_CASE("a Z-up centimetre file imports to the same Y-up metre pose", "[bvh][import][units]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 24, 60.0f);
  ImportedClip ym = import_bvh(make_bvh_document(s, c, 1.0), "y_m");
  CHECK(ym.report.scale == 1.0);
  CHECK(ym.report.up == UpAxis::Y);

  Skeleton sz = s;
  Clip cz = c;
  to_z_up(sz, cz);
  ImportedClip zcm = import_bvh(parse_bvh(write_bvh(make_bvh_document(sz, cz, 100.0))), "z_cm");
  CHECK(zcm.report.scale == Approx(0.01));
  CHECK(zcm.report.up == UpAxis::Z);
  ImportedClip ycmu = import_bvh(make_bvh_document(s, c, 1.0 / 0.056444), "y_cmu");
  CHECK(ycmu.report.scale == Approx(0.056444));

  for (const ImportedClip* other : {&zcm, &ycmu}) {
    REQUIRE(other->clip.frames == c.frames);
    for (int f = 0; f < c.frames; f += 5) {
      std::vector<Vec3> a = world(s, c, f), b = world(other->skeleton, other->clip, f);
      for (int j = 0; j < s.size(); ++j) CHECK((a[j] - b[j]).norm() < 1e-4f);
    }
  }
  // Hips stand at the test rig's height in metres.
  CHECK(world(zcm.skeleton, zcm.clip, 0)[0].y() == Approx(0.95f).margin(0.03f));

  // Explicit options win over inference.
  ImportOptions o;
  o.scale = 0.5;
  o.up = UpAxis::Y;
  ImportedClip forced = import_bvh(make_bvh_document(s, c, 1.0), "forced", o);
  CHECK(forced.report.scale == 0.5);
  CHECK(forced.skeleton.offsets[2].y() == Approx(-0.215f));
}

TEST_CASE("End Sites are removed from the imported skeleton", "[bvh][import]") {
  const char* text = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Head
	{
		OFFSET 0 60 0
		CHANNELS 3 Zrotation Xrotation Yrotation
		End Site
		{
			OFFSET 0 10 0
		}
	}
}
MOTION
Frames: 1
Frame Time: 0.0166667
0 95 0 0 0 0 0 0 0
)";
  ImportOptions o = keep_rate();
  o.scale = 0.01;
  o.up = UpAxis::Y;
  ImportedClip ic = import_bvh(parse_bvh(text), "t", o);
  CHECK(ic.skeleton.names == std::vector<std::string>{"Hips", "Head"});
  CHECK(ic.clip.positions.size() == 2);
  CHECK(!ic.report.warnings.empty());  // no legs: roles missing, said so
  // Without scale/up the missing roles make inference impossible: a clear error.
  CHECK_THROWS_WITH(import_bvh(parse_bvh(text), "t"), Catch::Contains("left_upper_leg"));
}

TEST_CASE("an added T-pose frame 0, all-zero and frozen frames are dropped and counted", "[bvh][import][cleanup]") {
  Skeleton s = test::biped();
  const int J = s.size();
  Clip c = test::biped_walk(s, 120, 120.0f);
  BvhDocument clean = make_bvh_document(s, c, 1.0 / 0.056444);
  const int C = clean.channel_count;

  ImportedClip base = import_bvh(clean, "clean", keep_rate());
  CHECK(base.report.dropped_reference == 0);
  CHECK(base.report.dropped_broken == 0);
  CHECK(base.clip.frames == 120);

  // T-pose (zero rotations, arms out) at the first frame's root position, then 2 all-zero rows,
  // then the first motion frame repeated 4 times (frozen start), then the motion.
  BvhDocument d = clean;
  std::vector<double> tpose(clean.data.begin(), clean.data.begin() + C);
  std::fill(tpose.begin() + 3, tpose.end(), 0.0);
  std::vector<double> zero(C, 0.0), first(clean.data.begin(), clean.data.begin() + C);
  std::vector<double> rows = tpose;
  for (int k = 0; k < 2; ++k) rows.insert(rows.end(), zero.begin(), zero.end());
  for (int k = 0; k < 4; ++k) rows.insert(rows.end(), first.begin(), first.end());
  d.data.insert(d.data.begin(), rows.begin(), rows.end());
  // An all-zero row inside the clip is interpolated, not cut.
  std::fill(d.data.begin() + static_cast<size_t>(7 + 50) * C, d.data.begin() + static_cast<size_t>(7 + 51) * C, 0.0);
  d.frames += 7;

  ImportedClip ic = import_bvh(d, "dirty", keep_rate());
  CHECK(ic.report.frames_in == 127);
  CHECK(ic.report.dropped_reference == 1);
  CHECK(ic.report.dropped_broken == 6);
  REQUIRE(ic.clip.frames == 120);
  for (int f : {0, 10, 49, 51, 119}) {
    std::vector<Vec3> a = world(base.skeleton, base.clip, f), b = world(ic.skeleton, ic.clip, f);
    for (int j = 0; j < J; ++j) CHECK((a[j] - b[j]).norm() < 1e-4f);
  }
  // The repaired frame lies between its neighbours.
  std::vector<Vec3> p49 = world(ic.skeleton, ic.clip, 49), p50 = world(ic.skeleton, ic.clip, 50),
                    p51 = world(ic.skeleton, ic.clip, 51);
  CHECK((p50[0] - 0.5f * (p49[0] + p51[0])).norm() < 1e-4f);

  // The options switch each step off.
  ImportOptions keep = keep_rate();
  keep.remove_reference_pose = false;
  keep.remove_broken_frames = false;
  keep.repair_motion = false;  // else the T-pose and the zero rows read as pose jumps and are cut
  ImportedClip raw = import_bvh(d, "raw", keep);
  CHECK(raw.clip.frames == 127);
  CHECK(raw.report.dropped_reference + raw.report.dropped_broken == 0);
}

TEST_CASE("a clip that is one still pose is kept whole", "[bvh][import][cleanup]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 1, 60.0f);
  Clip still = c;
  for (int f = 1; f < 10; ++f) {
    still.positions.insert(still.positions.end(), c.positions.begin(), c.positions.end());
    still.rotations.insert(still.rotations.end(), c.rotations.begin(), c.rotations.end());
  }
  still.frames = 10;
  ImportedClip ic = import_bvh(make_bvh_document(s, still), "still");
  CHECK(ic.clip.frames == 10);
  CHECK(ic.report.dropped_broken == 0);
}

TEST_CASE("import options are checked", "[bvh][import]") {
  Skeleton s = test::biped();
  BvhDocument d = make_bvh_document(s, test::biped_walk(s, 5, 60.0f));
  ImportOptions o;
  o.scale = -1;
  CHECK_THROWS_WITH(import_bvh(d, "x", o), Catch::Contains("scale"));
  o = ImportOptions{};
  o.role_map_json = R"({"hipz": "Hips"})";
  CHECK_THROWS_WITH(import_bvh(d, "x", o), Catch::Contains("unknown role 'hipz'"));
  CHECK_THROWS_AS(import_bvh_file("/nonexistent.bvh"), BvhError);
}
