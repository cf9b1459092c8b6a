#include <catch2/catch.hpp>

#include <string>

#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_pose.h"

using namespace mmrl;

namespace {

const char* kSimple = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Chest
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
1 2 3 10 20 30 4 5 6
-1 -2 -3 0 0 0 0 0 90
)";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

void check_simple(const BvhDocument& d) {
  REQUIRE(d.joints.size() == 3);
  CHECK(d.joints[0].name == "Hips");
  CHECK(d.joints[1].name == "Chest");
  CHECK(d.joints[1].parent == 0);
  CHECK(d.joints[2].end_site);
  CHECK(d.joints[2].name == "Chest_End");
  CHECK(d.joints[2].parent == 1);
  CHECK(d.joints[2].offset.y() == 5.0);
  CHECK(d.channel_count == 9);
  CHECK(d.joints[1].channel_offset == 6);
  CHECK(d.frames == 2);
  CHECK(d.frame_time == Approx(0.0333333));
  REQUIRE(d.data.size() == 18);
  CHECK(d.value(0, 4) == 20.0);
  CHECK(d.value(1, 8) == 90.0);
  CHECK(d.joints[0].channels[3] == BvhChannel::Zrotation);
}

}  // namespace

TEST_CASE("parses a plain file", "[bvh][parser]") { check_simple(parse_bvh(kSimple)); }

TEST_CASE("accepts CRLF line ends and tabs", "[bvh][parser]") {
  std::string crlf = replace_all(kSimple, "\n", "\r\n");
  check_simple(parse_bvh(crlf));
  std::string tabs = replace_all(replace_all(kSimple, "  ", "\t"), " ", "\t \t");
  check_simple(parse_bvh(tabs));
}

TEST_CASE("accepts exponent notation and signs", "[bvh][parser]") {
  std::string s = replace_all(kSimple, "1 2 3 10 20 30 4 5 6", "1e0 2.0E+00 +3 1.0e1 200e-1 3E1 .4e1 5. 6");
  BvhDocument d = parse_bvh(s);
  for (int c = 0; c < 9; ++c) CHECK(d.value(0, c) == Approx(parse_bvh(kSimple).value(0, c)));
}

TEST_CASE("accepts frame rows wrapped over several lines", "[bvh][parser]") {
  std::string s = replace_all(kSimple, "1 2 3 10 20 30 4 5 6\n-1 -2 -3 0 0 0 0 0 90",
                              "1 2 3\n10 20\n30 4 5 6 -1\n-2 -3 0 0\n0 0 0 90\n\n");
  check_simple(parse_bvh(s));
}

TEST_CASE("accepts joint names with spaces, braces on the name line and 'Frames :'", "[bvh][parser]") {
  std::string s = replace_all(kSimple, "JOINT Chest\n  {", "JOINT Bip01 Spine {");
  s = replace_all(s, "Frames: 2", "Frames : 2");
  s = replace_all(s, "Frame Time: 0.0333333", "Frame Time : 0.0333333");
  BvhDocument d = parse_bvh(s);
  CHECK(d.joints[1].name == "Bip01 Spine");
  CHECK(d.joints[2].name == "Bip01 Spine_End");
  CHECK(d.frames == 2);
}

TEST_CASE("any channel count and order per joint, including 9-channel joints", "[bvh][parser]") {
  const char* text = R"(HIERARCHY
ROOT root
{
	OFFSET 0 0 0
	CHANNELS 6 Zrotation Yrotation Xrotation Xposition Yposition Zposition
	JOINT nine
	{
		OFFSET 1 0 0
		CHANNELS 9 Xposition Yposition Zposition Xrotation Yrotation Zrotation Xscale Yscale Zscale
		JOINT one
		{
			OFFSET 0 1 0
			CHANNELS 1 Yrotation
			JOINT none
			{
				OFFSET 0 0 1
				CHANNELS 0
			}
		}
	}
}
MOTION
Frames: 1
Frame Time: 0.01
90 0 0 7 8 9  1 2 3 0 0 90 1 1 1  45
)";
  BvhDocument d = parse_bvh(text);
  REQUIRE(d.joints.size() == 4);
  CHECK(d.channel_count == 16);
  CHECK(d.joints[1].channels.size() == 9);
  CHECK(d.joints[1].channels[8] == BvhChannel::Zscale);
  CHECK(d.joints[2].channel_offset == 15);
  CHECK(d.joints[3].channels.empty());

  std::vector<int> index;
  Skeleton s = bvh_skeleton(d, &index);
  Clip c = bvh_clip(d, s, index);
  CHECK(s.size() == 4);
  // Root translation comes from its channels even though they follow the rotations.
  CHECK((c.position(0, 0, 4) - Vec3(7, 8, 9)).norm() < 1e-6f);
  // A non-root joint's position channels replace its offset.
  CHECK((c.position(0, 1, 4) - Vec3(1, 2, 3)).norm() < 1e-6f);
  CHECK((c.position(0, 3, 4) - Vec3(0, 0, 1)).norm() < 1e-6f);
  // 90 deg about Z takes +X to +Y.
  CHECK((c.rotation(0, 1, 4) * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-5f);
  CHECK((c.rotation(0, 2, 4) * Vec3::UnitZ() - Vec3(1, 0, 1).normalized()).norm() < 1e-5f);
}

TEST_CASE("rotation channels compose in the order listed", "[bvh][parser]") {
  const double v[3] = {30, 40, 50};
  const float d = 3.14159265f / 180.0f;
  Quat zxy = bvh_rotation({BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation}, v);
  Quat expect = Quat(Eigen::AngleAxisf(30 * d, Vec3::UnitZ())) * Quat(Eigen::AngleAxisf(40 * d, Vec3::UnitX())) *
                Quat(Eigen::AngleAxisf(50 * d, Vec3::UnitY()));
  CHECK(zxy.angularDistance(expect) < 1e-5f);
  Quat yxz = bvh_rotation({BvhChannel::Yrotation, BvhChannel::Xrotation, BvhChannel::Zrotation}, v);
  Quat expect2 = Quat(Eigen::AngleAxisf(30 * d, Vec3::UnitY())) * Quat(Eigen::AngleAxisf(40 * d, Vec3::UnitX())) *
                 Quat(Eigen::AngleAxisf(50 * d, Vec3::UnitZ()));
  CHECK(yxz.angularDistance(expect2) < 1e-5f);
  CHECK(zxy.angularDistance(yxz) > 0.1f);
}

TEST_CASE("errors name the source, the line and what was expected", "[bvh][parser]") {
  std::string s = replace_all(kSimple, "JOINT Chest\n  {\n", "JOINT Chest\n");
  try {
    parse_bvh(s, "walk.bvh");
    FAIL("no error");
  } catch (const BvhError& e) {
    CHECK(std::string(e.what()) == "walk.bvh:7: expected '{' after JOINT name, found 'OFFSET'");
  }
  CHECK_THROWS_WITH(parse_bvh(replace_all(kSimple, "Xrotation Yrotation\n  JOINT", "Xrotation Yrotatoin\n  JOINT")),
                    Catch::Contains("<memory>:5: expected 6 channel names") && Catch::Contains("found 'Yrotatoin'"));
  CHECK_THROWS_WITH(parse_bvh(replace_all(kSimple, "4 5 6", "4 nan 6")),
                    Catch::Contains(":19: expected a finite number (frame 0, channel 7), found 'nan'"));
  CHECK_THROWS_WITH(parse_bvh(replace_all(kSimple, "0 0 90", "0 0")),
                    Catch::Contains("expected 2 frames x 9 channels = 18 numbers, found only 17"));
  CHECK_THROWS_WITH(parse_bvh(replace_all(kSimple, "0.0333333", "0")), Catch::Contains("expected a positive frame time"));
  CHECK_THROWS_AS(parse_bvh(""), BvhError);
  CHECK_THROWS_AS(load_bvh_file("/nonexistent/x.bvh"), BvhError);
}
