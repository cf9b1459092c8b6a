// Edges the mutation run found unpinned: the brute-force tail (frame counts not divisible by 4) and ties.
#include <catch2/catch.hpp>

#include "feature_data.h"
#include "shared/search/search.h"

using namespace mmrl;
using mmrl::test::FeatureKind;

TEST_CASE("brute force skips non-searchable frames in its tail too", "[search]") {
  for (int frames : {2001, 2002, 2003}) {  // 1, 2 or 3 frames after the last group of four
    INFO(frames << " frames");
    Database db = test::feature_database(frames, FeatureKind::Uniform, 11);
    for (int f = db.frames / 4 * 4; f < db.frames; ++f) {
      db.searchable[f] = 0;
      const SearchResult r = search_brute_force(db, db.feature(f));
      CHECK(r.frame != f);
      CHECK(db.searchable[r.frame]);
      db.searchable[f] = 1;
      CHECK(search_brute_force(db, db.feature(f)).frame == f);  // and finds it when searchable
    }
  }
}

TEST_CASE("of equal-cost frames brute force and the index both return the first", "[search]") {
  Database db = test::feature_database(1500, FeatureKind::Uniform, 12);
  // Frames 1200 and 300 hold the same feature as frame 700: all three tie at cost 0.
  for (int d = 0; d < feature::kDims; ++d) {
    db.features[1200 * feature::kDims + d] = db.features[700 * feature::kDims + d];
    db.features[300 * feature::kDims + d] = db.features[700 * feature::kDims + d];
  }
  for (int f : {300, 700, 1200}) db.searchable[f] = 1;
  const SearchIndex index(db);
  const SearchResult b = search_brute_force(db, db.feature(1200)), i = index.search(db.feature(1200));
  CHECK(b.frame == 300);
  CHECK(i.frame == 300);
  CHECK(i.cost == 0.0f);
  // More copies than a leaf holds: they fill several leaves, and a leaf visited after the first tie is
  // still opened (its lowest partial cost equals the best, it does not exceed it) so the first frame wins.
  Database many = test::feature_database(1500, FeatureKind::Uniform, 12);
  for (int f = 1490; f >= 10; f -= 20) {
    for (int d = 0; d < feature::kDims; ++d) many.features[f * feature::kDims + d] = many.features[700 * feature::kDims + d];
    many.searchable[f] = 1;
  }
  const SearchIndex many_index(many);
  CHECK(search_brute_force(many, many.feature(700)).frame == 10);
  CHECK(many_index.search(many.feature(700)).frame == 10);
}
