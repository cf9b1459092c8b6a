#include <catch2/catch.hpp>

#include <dirent.h>

#include <map>
#include <set>
#include <string>

#include "shared/bvh/bvh_parser.h"
#include "test_paths.h"

using namespace mmrl;

namespace {

struct Expected {
  int line;
  const char* says;  // part of the message after "file:line: "
};

// Every file in tests/bvh/corpus and the error it must produce.
const std::map<std::string, Expected>& corpus() {
  static const std::map<std::string, Expected> m = {
      {"bad_frame_count.bvh", {22, "expected a frame count after 'Frames:', found 'two'"}},
      {"binary_garbage.bvh", {1, "expected 'HIERARCHY' at the start of a BVH file, found '\\x00"}},
      {"channel_count_missing.bvh", {5, "expected a channel count (0..64) after CHANNELS of 'Hips', found 'Xposition'"}},
      {"channel_count_negative.bvh", {9, "expected a channel count (0..64) after CHANNELS of 'LeftUpLeg', found '-3'"}},
      {"channel_count_too_high.bvh", {10, "expected 4 channel names (Xposition..Zrotation) for 'LeftUpLeg', channel 4, found 'JOINT'"}},
      {"empty.bvh", {1, "expected 'HIERARCHY' at the start of a BVH file, found end of file"}},
      {"huge_value.bvh", {25, "expected a finite number (frame 1, channel 9), found '1e999'"}},
      {"inf_value.bvh", {25, "expected a finite number (frame 1, channel 9), found '-inf'"}},
      {"missing_brace_after_joint.bvh", {7, "expected '{' after JOINT name, found 'OFFSET'"}},
      {"missing_frame_time.bvh", {23, "expected 'Frame' after the frame count, found '0'"}},
      {"missing_joint_name.bvh", {10, "expected a joint name after JOINT"}},
      {"missing_motion.bvh", {21, "expected 'MOTION' after the hierarchy, found end of file"}},
      {"missing_offset.bvh", {8, "expected 'OFFSET' after '{' of 'LeftUpLeg', found 'CHANNELS'"}},
      {"motion_misspelt.bvh", {21, "expected 'MOTION' after the hierarchy, found 'MOTON'"}},
      {"nan_value.bvh", {25, "expected a finite number (frame 1, channel 1), found 'nan'"}},
      {"negative_frame_count.bvh", {22, "expected a frame count of 0..100000000, found '-2'"}},
      {"negative_frame_time.bvh", {23, "expected a positive frame time, found '-0.0333333'"}},
      {"no_hierarchy_keyword.bvh", {1, "expected 'HIERARCHY' at the start of a BVH file, found 'ROOT'"}},
      {"no_root.bvh", {2, "expected 'ROOT' after HIERARCHY, found 'JOINT'"}},
      {"non_numeric_value.bvh", {24, "expected a number (frame 0, channel 9), found '2O'"}},
      {"short_offset.bvh", {9, "expected 3 OFFSET numbers of 'LeftUpLeg', found 'CHANNELS'"}},
      {"stray_token_in_joint.bvh", {10, "expected JOINT, End Site or '}' closing 'LeftUpLeg', found 'BONE'"}},
      {"too_few_numbers.bvh", {26, "expected 2 frames x 12 channels = 24 numbers, found only 21"}},
      {"too_many_numbers.bvh", {26, "expected end of file after 2 frames x 12 channels, found '0'"}},
      {"truncated_hierarchy.bvh", {14, "expected JOINT, End Site or '}' closing 'LeftLeg', found end of file"}},
      {"unclosed_end_site.bvh", {20, "expected JOINT, End Site or '}' closing 'Hips', found 'MOTION'"}},
      {"unknown_channel.bvh", {9, "expected 3 channel names (Xposition..Zrotation) for 'LeftUpLeg', channel 2, found 'Xrotaton'"}},
      {"zero_frame_time.bvh", {23, "expected a positive frame time, found '0'"}},
      // Bounds (fuzzing): rates outside 1..10000 fps, and a frame count the file does not hold.
      {"tiny_frame_time.bvh", {23, "expected a frame time of 0.0001..1 s (10000..1 frames per second), found '1e-40'"}},
      {"huge_frame_time.bvh", {23, "expected a frame time of 0.0001..1 s (10000..1 frames per second), found '1e6'"}},
      {"announced_frames_missing.bvh", {26, "expected 100000000 frames x 12 channels = 1200000000 numbers, found only 24"}},
  };
  return m;
}

std::set<std::string> bvh_files(const std::string& dir) {
  std::set<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".bvh") out.insert(n);
    }
    closedir(d);
  }
  return out;
}

}  // namespace

TEST_CASE("every broken corpus file fails with file, line and what was expected", "[bvh][corpus]") {
  const std::string dir = test::source_dir() + "/tests/bvh/corpus";
  std::set<std::string> files = bvh_files(dir);
  REQUIRE(files.size() == corpus().size());
  for (const std::string& f : files) {
    INFO(f);
    auto it = corpus().find(f);
    REQUIRE(it != corpus().end());  // a new corpus file needs its expected error listed above
    const std::string path = dir + "/" + f;
    std::string message;
    try {
      load_bvh_file(path);
    } catch (const BvhError& e) {
      message = e.what();
    }
    const std::string prefix = path + ":" + std::to_string(it->second.line) + ": ";
    CHECK(message.compare(0, prefix.size(), prefix) == 0);
    CHECK_THAT(message, Catch::Contains(it->second.says));
  }
}
