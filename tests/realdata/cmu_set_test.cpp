// The CMU set shipped in data/cmu (always in the repository): its manifest and size, every take through the
// importer, and one database from both rigs against each rig built alone.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "shared/bvh/motion_repair.h"
#include "shared/db/database_sources.h"
#include "shared/db/source_stats.h"
#include "test_paths.h"

using namespace mmrl;
namespace fs = std::filesystem;

namespace {

std::string set_dir() { return test::source_dir() + "/data/cmu"; }

std::vector<std::string> manifest_files() {
  std::ifstream in(set_dir() + "/manifest.csv");
  std::vector<std::string> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) out.push_back(line.substr(0, line.find(',')));
  return out;
}

DatabaseBuildOptions mirrored() { return DatabaseBuildOptions{}; }

const std::vector<SourceStats>& combined() {
  static const std::vector<SourceStats> s =
      compute_source_stats(build_database_from_bvh({set_dir() + "/cmu16", set_dir() + "/cmu-mb"}, {}, mirrored()));
  return s;
}

}  // namespace

TEST_CASE("data/cmu: manifest, credit line, at most 8 MB", "[realdata][cmu]") {
  const std::vector<std::string> files = manifest_files();
  CHECK(files.size() == 89);
  uintmax_t bytes = 0;
  for (const std::string& f : files) {
    INFO(f);
    REQUIRE(fs::exists(set_dir() + "/" + f));
    bytes += fs::file_size(set_dir() + "/" + f);
  }
  size_t on_disk = 0;
  for (const char* sub : {"cmu16", "cmu-mb"}) on_disk += std::distance(fs::directory_iterator(set_dir() + "/" + sub), {});
  CHECK(on_disk == files.size());  // nothing unlisted
  CHECK(bytes <= 8u * 1024 * 1024);
  std::ifstream readme(set_dir() + "/README.md");
  std::stringstream ss;
  ss << readme.rdbuf();
  CHECK_THAT(ss.str(), Catch::Contains("The data used in this project was obtained from mocap.cs.cmu.edu."));
  CHECK_THAT(ss.str(), Catch::Contains("NSF EIA-0196217"));
}

TEST_CASE("data/cmu: every take imports with plausible motion, the known glitches are repaired", "[realdata][cmu]") {
  std::set<std::string> repaired;
  for (const std::string& f : manifest_files()) {
    INFO(f);
    const ImportedClip ic = import_bvh_file(set_dir() + "/" + f);
    CHECK(ic.clip.fps == 60.0f);
    CHECK(ic.roles.complete());
    CHECK(ic.roles.left_hand >= 0);
    CHECK(ic.report.warnings.empty());
    const MotionSpeeds peak = peak_speeds(ic.skeleton, ic.clip);
    CHECK(peak.root < 6.0f);   // the fastest take is a 5 m/s run
    CHECK(peak.joint < 10.0f);
    if (ic.report.root_jumps + ic.report.frames_interpolated + ic.report.frames_cut > 0) repaired.insert(ic.clip.name);
    CHECK(ic.report.ground_shift == 0.0);  // every take stands on its floor
  }
  // 16_28 starts with a pose jump (cut), 08_07's frozen start ends in a root jump (stitched).
  CHECK(repaired == std::set<std::string>{"16_28", "08_07"});
}

TEST_CASE("data/cmu: both rigs in one database keep each rig's contacts and foot skating within 10%", "[realdata][cmu]") {
  REQUIRE(combined().size() == 2);
  for (const SourceStats& s : combined()) {
    const auto alone = compute_source_stats(build_database_from_bvh({set_dir() + "/" + s.source}, {}, mirrored()));
    REQUIRE(alone.size() == 1);
    INFO(s.source << ": contacts " << s.contact_ratio[0] << "/" << s.contact_ratio[1] << " (alone " << alone[0].contact_ratio[0]
                  << "/" << alone[0].contact_ratio[1] << "), skate " << s.contact_foot_speed << " m/s (alone "
                  << alone[0].contact_foot_speed << ")");
    CHECK(s.frames == alone[0].frames);
    for (int side = 0; side < 2; ++side) CHECK(s.contact_ratio[side] == Approx(alone[0].contact_ratio[side]).epsilon(0.10));
    CHECK(s.contact_foot_speed == Approx(alone[0].contact_foot_speed).epsilon(0.10));
    CHECK(s.contact_foot_speed < 0.1);
    // Walks and runs in both; turns mostly from subject 16.
    CHECK(s.speed_share[2] + s.speed_share[3] > 0.5);  // 0.75-1.75 m/s
    CHECK(s.speed_share[5] > 0.05);                    // 2.5-3.5 m/s
  }
  const SourceStats& s16 = combined()[0];
  CHECK(s16.source == "cmu16");
  CHECK(s16.turn_left[2] > 0.05);  // 45-90 degrees within a second, either way (mirrored)
  CHECK(s16.turn_right[2] > 0.05);
}
