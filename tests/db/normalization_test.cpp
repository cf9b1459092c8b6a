// Per-block normalization, stored ranges and the searchable mask.
#include <catch2/catch.hpp>

#include <cmath>

#include "shared/db/database.h"
#include "test_motion.h"

using namespace mmrl;

namespace {

Database varied_db(const std::array<float, 7>& weights) {
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::varied_walk(m.skeleton, 500, 0.0f));
  m.clips.push_back(test::varied_walk(m.skeleton, 300, 1.3f));
  m.clips.back().name = "second";
  m.clips.push_back(test::varied_walk(m.skeleton, 50, 0.4f));  // too short to search at all
  m.clips.back().name = "short";
  DatabaseBuildOptions o;
  o.mirror = false;
  o.block_weights = weights;
  return build_database(m, test::leg_roles(), o);
}

}  // namespace

TEST_CASE("searchable frames keep their +60 look-ahead inside the clip", "[db][normalization]") {
  Database db = varied_db({1, 1, 1, 1, 1, 1, 1});
  REQUIRE(db.clip_names.size() == 3);
  REQUIRE(db.frames == 850);
  CHECK(db.range_starts == std::vector<int>{0, 500, 800});
  CHECK(db.range_stops == std::vector<int>{500, 800, 850});
  int count = 0;
  for (int f = 0; f < db.frames; ++f) {
    const int c = db.clip_of(f);
    const bool expect = f + 60 < db.range_stops[c];
    INFO("frame " << f);
    CHECK(bool(db.searchable[f]) == expect);
    count += db.searchable[f];
  }
  CHECK(count == (500 - 60) + (300 - 60));
  CHECK(db.clip_of(499) == 0);
  CHECK(db.clip_of(500) == 1);
  CHECK(db.clip_of(849) == 2);
}

// Holden's convention, as features.h/database.h state: scale = block std / weight, so a block's
// normalized std equals its weight (a heavier block counts more in the search distance).
TEST_CASE("normalized features: mean 0 per dim, block std = weight", "[db][normalization]") {
  const std::array<float, 7> w{1.0f, 2.0f, 0.5f, 1.0f, 1.5f, 3.0f, 1.0f};
  Database db = varied_db(w);
  std::vector<int> rows;
  for (int f = 0; f < db.frames; ++f)
    if (db.searchable[f]) rows.push_back(f);
  const double n = rows.size();
  std::array<double, 27> mean{}, var{};
  for (int f : rows)
    for (int d = 0; d < 27; ++d) mean[d] += db.feature(f)[d] / n;
  for (int f : rows)
    for (int d = 0; d < 27; ++d) var[d] += std::pow(db.feature(f)[d] - mean[d], 2) / n;
  for (int d = 0; d < 27; ++d) CHECK(mean[d] == Approx(0).margin(1e-4));
  for (int b = 0; b < 7; ++b) {
    const auto& blk = feature::kBlocks[b];
    double s = 0;
    for (int d = blk.begin; d < blk.begin + blk.dims; ++d) s += std::sqrt(var[d]) / blk.dims;
    INFO("block " << blk.name);
    CHECK(s == Approx(w[b]).epsilon(1e-3));
    for (int d = blk.begin + 1; d < blk.begin + blk.dims; ++d) CHECK(db.feature_scale[d] == db.feature_scale[blk.begin]);
  }
  CHECK(db.block_weights == w);
}

TEST_CASE("normalize/denormalize invert each other and match the stored features", "[db][normalization]") {
  Database db = varied_db({1, 1, 1, 1, 1, 1, 1});
  for (int f : {0, 123, 600, 845}) {
    float v[27];
    compute_raw_features(db, f, v);
    float raw[27];
    std::copy(v, v + 27, raw);
    normalize_features(db, v);
    for (int d = 0; d < 27; ++d) CHECK(v[d] == Approx(db.feature(f)[d]).margin(1e-5));
    denormalize_features(db, v);
    for (int d = 0; d < 27; ++d) CHECK(v[d] == Approx(raw[d]).margin(1e-5));
  }
}

TEST_CASE("feature_min/max span the searchable frames' normalized features", "[db][normalization]") {
  Database db = varied_db({1, 1, 1, 1, 1, 1, 1});
  REQUIRE(db.feature_min.size() == 27);
  REQUIRE(db.feature_max.size() == 27);
  int varying = 0;
  for (int d = 0; d < 27; ++d) {
    float lo = 1e30f, hi = -1e30f;
    for (int f = 0; f < db.frames; ++f)
      if (db.searchable[f]) lo = std::min(lo, db.feature(f)[d]), hi = std::max(hi, db.feature(f)[d]);
    CHECK(db.feature_min[d] == lo);
    CHECK(db.feature_max[d] == hi);
    CHECK(lo <= hi);
    varying += lo < hi;
  }
  CHECK(varying >= 20);  // the legs swing about X only, so a few dims (e.g. foot x) are constant
}
