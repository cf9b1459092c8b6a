// The loader checks values, not only structure: a database whose numbers cannot be played (NaN or
// zero-length rotations, infinite scales, root velocities of 1e30, searchable frames whose look-ahead
// leaves the clip) is refused with a message naming the field and the frame. `db build` refuses one
// with no searchable frame at all.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "shared/db/database.h"
#include "shared/db/database_check.h"
#include "shared/db/database_payload.h"
#include "small_db.h"

using namespace mmrl;

namespace {

using test::small_db;

// The damaged database goes through a file (the checksum is recomputed: the damage is in the values).
std::string load_error(const Database& db) {
  const std::vector<uint8_t> bytes = serialize_database(db);
  try {
    deserialize_database(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a database with unplayable values is refused naming the field and the frame", "[db][io][values]") {
  const Database good = small_db();
  REQUIRE(load_error(good).empty());
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const int f = 150;  // in the first clip
  const std::string clip = "frame 150 (clip '" + good.clip_names[0] + "')";
  struct Case {
    const char* what;
    std::function<void(Database&)> damage;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"NaN rotation", [&](Database& d) { d.rotations[f * d.joints() + 2] = Quat(nan, 0, 0, 0); },
       "rotations: " + clip + ", joint 2"},
      {"zero-length rotation", [&](Database& d) { d.rotations[f * d.joints() + 1] = Quat(0, 0, 0, 0); },
       "not a unit rotation (length 0)"},
      {"zero-length root rotation", [&](Database& d) { d.root_rotations[f] = Quat(0, 0, 0, 0); },
       "root rotations: " + clip},
      {"infinite feature scale", [&](Database& d) { d.feature_scale[4] = inf; }, "feature scale: dimension 4 is inf"},
      {"root velocity 1e30", [&](Database& d) { d.root_velocities[f] = Vec3(1e30f, 0, 0); },
       "root velocities: " + clip},
      {"root angular velocity NaN", [&](Database& d) { d.root_angular_velocities[f].y() = nan; },
       "root angular velocities: " + clip},
      {"NaN hip position", [&](Database& d) { d.hip_positions[f].x() = nan; }, "hip positions: " + clip},
      {"infinite root position", [&](Database& d) { d.root_positions[f].z() = inf; }, "root positions: " + clip},
      {"NaN feature", [&](Database& d) { d.features[f * feature::kDims + 20] = nan; },
       "features: " + clip + ", dimension 20"},
      {"NaN feature mean", [&](Database& d) { d.feature_mean[0] = nan; }, "feature mean: dimension 0"},
      {"feature range upside down", [&](Database& d) { std::swap(d.feature_min[3], d.feature_max[3]); },
       "feature range: dimension 3"},
      {"negative block weight", [&](Database& d) { d.block_weights[1] = -1; }, "block weights: block 1"},
      {"infinite skeleton offset", [&](Database& d) { d.skeleton.offsets[3].y() = inf; }, "skeleton offsets: joint 3"},
      {"searchable exactly 60 frames before the clip's end (its +60 frame is the next clip's)",
       [&](Database& d) { d.searchable[d.range_stops[0] - 60] = 1; },
       "searchable: frame " + std::to_string(good.range_stops[0] - 60) + " (clip '" + good.clip_names[0] +
           "') is marked searchable but its 60-frame look-ahead runs past the clip's end"},
      {"searchable near the clip's end",
       [&](Database& d) { d.searchable[d.range_stops[0] - 10] = 1; },
       "searchable: frame " + std::to_string(good.range_stops[0] - 10) + " (clip '" + good.clip_names[0] +
           "') is marked searchable but its 60-frame look-ahead runs past the clip's end"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    Database d = good;
    c.damage(d);
    const std::string e = load_error(d);
    CHECK_THAT(e, Catch::Contains(c.says));
    CHECK_THAT(e, Catch::StartsWith("database file: "));
  }
}

TEST_CASE("a database without a searchable frame is refused as unusable, short clips are named", "[db][values]") {
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::straight_walk(m.skeleton, 2, 1.0f, 0.0f));  // a 2-frame file
  DatabaseBuildOptions o;
  o.mirror = false;
  const Database tiny = build_database(m, test::leg_roles(), o);
  CHECK_THROWS_WITH(check_database_usable(tiny), Catch::Contains("no frame is searchable"));

  Motion both = m;
  both.clips.push_back(test::varied_walk(m.skeleton, 200, 0.0f));
  const Database db = build_database(both, test::leg_roles(), o);
  const std::vector<std::string> warnings = check_database_usable(db);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("has 2 frames, fewer than the 61 a searchable frame needs"));
}
