// Every number the importer takes is bounded before it sizes an allocation or an index: frame
// rates (1..10000 fps), frame counts, resampled lengths, option values. Found by fuzzing: a frame
// time of 1e-40 crashed the importer, one of 1e6 allocated gigabytes.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "biped.h"
#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/bvh/resample.h"

using namespace mmrl;

namespace {

// A walk sampled at `motion_fps`, labelled with `frame_time` (the importer's cleanup cuts a walk whose
// label makes it impossibly fast, so the accepted rates get motion sampled at their own rate).
BvhDocument walk_document(int frames, double frame_time, float motion_fps = 60.0f) {
  const Skeleton s = test::biped();
  BvhDocument d = make_bvh_document(s, test::biped_walk(s, frames, motion_fps));
  d.frame_time = frame_time;
  return d;
}

}  // namespace

TEST_CASE("frame times outside 0.0001..1 s are refused before import", "[bvh][bounds]") {
  for (double ft : {1e-40, 1e-300, 5e-5, 2.0, 1e6, 1e10}) {
    INFO("frame time " << ft);
    // The document as built in memory (the parser refuses these already; see the corpus).
    CHECK_THROWS_WITH(import_bvh(walk_document(2, ft), "x"), Catch::Contains("outside 0.0001..1 s"));
    std::string text = write_bvh(walk_document(2, 1.0 / 60));
    const size_t at = text.find("Frame Time:"), eol = text.find('\n', at);
    std::ostringstream line;
    line << "Frame Time: " << ft;
    text.replace(at, eol - at, line.str());
    CHECK_THROWS_WITH(parse_bvh(text), Catch::Contains("expected a frame time of 0.0001..1 s"));
  }
  // The bounds themselves are rates real files use: 1 fps and 10 kHz import.
  CHECK(import_bvh(walk_document(3, 1.0, 1.0f), "slow").clip.frames == 121);
  CHECK(import_bvh(walk_document(200, 1e-4, 1e4f), "fast").clip.frames == 2);
}

TEST_CASE("a frame count the clip cannot hold is refused, not allocated", "[bvh][bounds]") {
  // Zero channels: the file holds no numbers, yet the header asks for 100 million frames of poses.
  const char* text =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 0\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 100000000\nFrame Time: 0.01\n";
  const BvhDocument d = parse_bvh(text);
  CHECK_THROWS_WITH(import_bvh(d, "empty"), Catch::Contains("more than a clip may hold"));
  // Frames within kMaxClipFrames, but frames x joints beyond kMaxClipJointFrames: 500,000 frames of a
  // 101-joint chain would be 50 million joint poses.
  std::string chain = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 0\n";
  for (int j = 0; j < 100; ++j) chain += "JOINT j" + std::to_string(j) + "\n{\n OFFSET 0 0.01 0\n CHANNELS 0\n";
  chain += "End Site\n{\n OFFSET 0 0.01 0\n}\n";
  for (int j = 0; j < 101; ++j) chain += "}\n";
  chain += "MOTION\nFrames: 500000\nFrame Time: 0.01\n";
  const BvhDocument wide = parse_bvh(chain);
  REQUIRE(static_cast<double>(wide.frames) * wide.joints.size() > kMaxClipJointFrames);
  REQUIRE(wide.frames <= kMaxClipFrames);
  CHECK_THROWS_WITH(import_bvh(wide, "wide"), Catch::Contains("more than a clip may hold"));
}

TEST_CASE("resampling refuses a length beyond the clip bounds", "[bvh][bounds][resample]") {
  const Skeleton s = test::biped();
  Clip c = test::biped_walk(s, 2, 60.0f);
  c.fps = 1e-3f;  // 1000 s between the two frames: 60,001 frames at 60 fps is fine...
  CHECK(resample_clip(c, s.size(), 60.0).frames == 60001);
  c.fps = 1e-6f;  // ...60 million is not
  CHECK_THROWS_WITH(resample_clip(c, s.size(), 60.0), Catch::Contains("at most 1000000 frames"));
  c.fps = std::numeric_limits<float>::infinity();
  CHECK_THROWS(resample_clip(c, s.size(), 60.0));
  c.fps = 60.0f;
  CHECK_THROWS(resample_clip(c, s.size(), std::nan("")));
}

TEST_CASE("import options outside their ranges are refused", "[bvh][bounds]") {
  const BvhDocument d = walk_document(5, 1.0 / 60);
  for (double fps : {-1.0, 0.5, 20000.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    ImportOptions o;
    o.target_fps = fps;
    INFO("target fps " << fps);
    CHECK_THROWS_WITH(import_bvh(d, "x", o), Catch::Contains("target fps"));
  }
  for (double scale : {-1.0, 1e7, std::nan("")}) {
    ImportOptions o;
    o.scale = scale;
    INFO("scale " << scale);
    CHECK_THROWS_WITH(import_bvh(d, "x", o), Catch::Contains("scale"));
  }
}
