#include <catch2/catch.hpp>

#include <cstdio>

#include "biped.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_pose.h"
#include "shared/bvh/bvh_writer.h"

using namespace mmrl;

namespace {

void check_same(const BvhDocument& a, const BvhDocument& b) {
  REQUIRE(a.joints.size() == b.joints.size());
  for (size_t j = 0; j < a.joints.size(); ++j) {
    CHECK(a.joints[j].name == b.joints[j].name);
    CHECK(a.joints[j].parent == b.joints[j].parent);
    CHECK(a.joints[j].end_site == b.joints[j].end_site);
    CHECK(a.joints[j].channels == b.joints[j].channels);
    CHECK(a.joints[j].channel_offset == b.joints[j].channel_offset);
    CHECK((a.joints[j].offset - b.joints[j].offset).norm() < 1e-6);
  }
  CHECK(a.channel_count == b.channel_count);
  CHECK(a.frames == b.frames);
  CHECK(a.frame_time == Approx(b.frame_time).epsilon(1e-8));
  REQUIRE(a.data.size() == b.data.size());
  for (size_t i = 0; i < a.data.size(); ++i) CHECK(a.data[i] == Approx(b.data[i]).epsilon(1e-8).margin(1e-9));
}

const char* kDoc = R"(HIERARCHY
ROOT pelvis
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT lfemur
	{
		OFFSET 11.446 0 0
		CHANNELS 9 Xposition Yposition Zposition Yrotation Xrotation Zrotation Xscale Yscale Zscale
		End Site
		{
			OFFSET 0 -42.0304 0
		}
	}
	JOINT thorax
	{
		OFFSET 0 11.2556 -5
		CHANNELS 2 Xrotation Yrotation
	}
}
MOTION
Frames: 3
Frame Time: 0.00833333
11.0313 80.2491 -131.905 4.08156 -7.12083 -2.17337 1 2 3 -4.70134e-7 -21.7718 3.06939 1 1 1 0.1 0.2
1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17
-1 -2 -3 -4 -5 -6 -7 -8 -9 -10 -11 -12 -13 -14 -15 -16 123456.789
)";

}  // namespace

TEST_CASE("parse(write(d)) reproduces a parsed document", "[bvh][writer]") {
  BvhDocument d = parse_bvh(kDoc);
  BvhDocument back = parse_bvh(write_bvh(d), "written");
  check_same(d, back);
  // And writing is stable.
  CHECK(write_bvh(back) == write_bvh(d));
}

TEST_CASE("save_bvh_file / load_bvh_file round trip", "[bvh][writer]") {
  BvhDocument d = parse_bvh(kDoc);
  std::string path = "mmrl_writer_test.bvh";
  save_bvh_file(path, d);
  check_same(d, load_bvh_file(path));
  std::remove(path.c_str());
}

TEST_CASE("make_bvh_document writes a clip that reads back to the same pose", "[bvh][writer]") {
  Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 20, 30.0f);
  const int J = s.size();
  c.positions[5 * J + 2] += Vec3(0.01f, 0.02f, 0.0f);  // a non-root joint that moves gets position channels
  BvhDocument d = make_bvh_document(s, c, 100.0);
  BvhDocument back = parse_bvh(write_bvh(d));
  std::vector<int> index;
  Skeleton s2 = bvh_skeleton(back, &index);
  Clip c2 = bvh_clip(back, s2, index);
  REQUIRE(s2.names == s.names);
  REQUIRE(c2.frames == c.frames);
  CHECK(back.joints[2].channels.size() == 6);
  CHECK(back.joints[1].channels.size() == 3);
  for (int f = 0; f < c.frames; ++f)
    for (int j = 0; j < J; ++j) {
      CHECK((c2.position(f, j, J) / 100.0f - c.position(f, j, J)).norm() < 1e-5f);
      CHECK(c2.rotation(f, j, J).angularDistance(c.rotation(f, j, J)) < 1e-4f);
    }
}

TEST_CASE("writer rejects inconsistent documents", "[bvh][writer]") {
  BvhDocument d = parse_bvh(kDoc);
  d.data.pop_back();
  CHECK_THROWS_WITH(write_bvh(d), Catch::Contains("expected 3 frames x 17 channels"));
  CHECK_THROWS(write_bvh(BvhDocument{}));
}
