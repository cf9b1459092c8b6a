#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "shared/db/features.h"
#include "shared/env/matching_step.h"

using namespace mmrl;

namespace {
// Only the range matters to sanitize_action: build it by hand.
Database range_database() {
  Database db;
  db.feature_min.assign(feature::kDims, 0.0f);
  db.feature_max.assign(feature::kDims, 0.0f);
  for (int d = 0; d < feature::kDims; ++d) {
    db.feature_min[d] = -1.0f - 0.1f * d;
    db.feature_max[d] = 2.0f + 0.1f * d;
  }
  return db;
}
}  // namespace

TEST_CASE("sanitize_action keeps in-range values and clamps the rest to the trajectory range", "[env][sanitize]") {
  Database db = range_database();
  float in[12], out[12];
  for (int i = 0; i < 12; ++i) in[i] = 0.25f * (i % 3) - 0.5f;  // inside every range
  in[2] = 1000.0f;
  in[7] = -1000.0f;
  REQUIRE(sanitize_action(db, in, out));
  for (int i = 0; i < 12; ++i) {
    const int d = feature::kTrajectoryBegin + i;
    if (i == 2) CHECK(out[i] == db.feature_max[d]);
    else if (i == 7) CHECK(out[i] == db.feature_min[d]);
    else CHECK(out[i] == in[i]);
  }
}

TEST_CASE("sanitize_action rejects NaN and infinity", "[env][sanitize]") {
  Database db = range_database();
  float out[12];
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    for (int slot : {0, 5, 11}) {
      float in[12] = {};
      in[slot] = bad;
      CHECK_FALSE(sanitize_action(db, in, out));
    }
  }
}

TEST_CASE("sanitize_action needs the database's range", "[env][sanitize]") {
  Database db;
  float in[12] = {}, out[12];
  CHECK_THROWS_WITH(sanitize_action(db, in, out), Catch::Contains("feature_min"));
}
