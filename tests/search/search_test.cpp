#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "feature_data.h"
#include "shared/search/search.h"

using namespace mmrl;
using mmrl::test::FeatureKind;

namespace {

// Same frame, or (a tie) the same cost; and never a non-searchable frame.
void check_exact(const Database& db, const SearchIndex& index, int queries, bool realistic, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  int same = 0;
  for (int i = 0; i < queries; ++i) {
    float q[27];
    if (realistic) {
      realistic_query(db, rng, q);
    } else {
      for (float& v : q) v = 1.5f * normal(rng);
    }
    SearchResult ref = search_brute_force(db, q);
    SearchResult got = index.search(q);
    REQUIRE(got.frame >= 0);
    REQUIRE(db.searchable[got.frame]);
    REQUIRE(got.cost == Approx(feature_cost(db.feature(got.frame), q)).margin(1e-5));
    if (got.frame == ref.frame) {
      ++same;
    } else {
      INFO("query " << i << " brute " << ref.frame << " (" << ref.cost << ") index " << got.frame << " ("
                    << got.cost << ")");
      REQUIRE(std::abs(got.cost - ref.cost) <= 1e-5f);
    }
  }
  CHECK(same >= queries * 99 / 100);  // ties are rare on continuous data
}

}  // namespace

TEST_CASE("brute force scans only searchable frames", "[search]") {
  Database db = test::feature_database(2000, FeatureKind::Uniform, 1);
  for (int f = 0; f < db.frames; f += 3) db.searchable[f] = 0;
  for (int f = 0; f < db.frames; f += 97) {
    SearchResult r = search_brute_force(db, db.feature(f));
    REQUIRE(r.frame >= 0);
    CHECK(db.searchable[r.frame]);
    if (db.searchable[f]) {
      CHECK(r.frame == f);
      CHECK(r.cost == 0.0f);
    } else {
      CHECK(r.frame != f);
      CHECK(r.cost > 0.0f);
    }
  }
}

TEST_CASE("index equals brute force on random data", "[search]") {
  Database db = test::feature_database(8000, FeatureKind::Uniform, 2);
  SearchIndex index(db);
  CHECK(index.size() == static_cast<int>(std::count(db.searchable.begin(), db.searchable.end(), 1)));
  check_exact(db, index, 10000, false, 20);
}

TEST_CASE("index equals brute force on clustered data", "[search]") {
  Database db = test::feature_database(8000, FeatureKind::Clustered, 3);
  SearchIndex index(db);
  check_exact(db, index, 5000, false, 30);
  check_exact(db, index, 5000, true, 31);
}

TEST_CASE("index equals brute force on motion-like data with realistic queries", "[search]") {
  Database db = test::feature_database(20000, FeatureKind::MotionLike, 4);
  SearchIndex index(db);
  check_exact(db, index, 10000, true, 40);
}

TEST_CASE("index equals brute force on locomotion-like data with realistic queries", "[search]") {
  Database db = test::feature_database(20000, FeatureKind::Locomotion, 41);
  SearchIndex index(db);
  check_exact(db, index, 10000, true, 42);
}

TEST_CASE("index never returns non-searchable frames", "[search]") {
  Database db = test::feature_database(6000, FeatureKind::MotionLike, 5);
  SearchIndex index(db);
  int checked = 0;
  for (int f = 0; f < db.frames; ++f) {
    if (db.searchable[f]) continue;
    SearchResult r = index.search(db.feature(f));  // its own feature: cost 0 if it were indexed
    REQUIRE(r.frame >= 0);
    REQUIRE(r.frame != f);
    REQUIRE(db.searchable[r.frame]);
    REQUIRE(r.frame == search_brute_force(db, db.feature(f)).frame);
    ++checked;
  }
  CHECK(checked > 500);
}

TEST_CASE("a known initial candidate gives the same answer", "[search]") {
  Database db = test::feature_database(10000, FeatureKind::MotionLike, 6);
  SearchIndex index(db);
  std::mt19937_64 rng(60);
  for (int i = 0; i < 2000; ++i) {
    float q[27];
    realistic_query(db, rng, q);
    int start = static_cast<int>(rng() % db.frames);
    while (!db.searchable[start]) start = (start + 1) % db.frames;
    SearchResult ref = search_brute_force(db, q);
    SearchResult with_cost = index.search(q, {start, feature_cost(db.feature(start), q)});
    SearchResult frame_only = index.search(q, {start, std::numeric_limits<float>::infinity()});
    REQUIRE(std::abs(with_cost.cost - ref.cost) <= 1e-5f);
    REQUIRE(frame_only.frame == with_cost.frame);
  }
}

TEST_CASE("batch search equals single searches, threaded or not", "[search]") {
  Database db = test::feature_database(10000, FeatureKind::MotionLike, 7);
  SearchIndex index(db);
  std::mt19937_64 rng(70);
  const int n = 500;
  std::vector<float> queries(n * 27);
  for (int i = 0; i < n; ++i) realistic_query(db, rng, &queries[i * 27]);
  std::vector<SearchResult> one(n), two(n);
  index.search_batch(queries.data(), n, one.data());
  index.search_batch(queries.data(), n, two.data(), 2);
  for (int i = 0; i < n; ++i) {
    SearchResult s = index.search(&queries[i * 27]);
    REQUIRE(one[i].frame == s.frame);
    REQUIRE(one[i].cost == s.cost);
    REQUIRE(two[i].frame == s.frame);
  }
}

TEST_CASE("bad input is rejected with a message", "[search]") {
  Database db = test::feature_database(500, FeatureKind::Uniform, 8);
  SearchIndex index(db);
  float q[27] = {};
  q[20] = std::nanf("");
  CHECK_THROWS_WITH(index.search(q), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(search_brute_force(db, q), Catch::Contains("not finite"));
  q[20] = INFINITY;
  std::vector<SearchResult> out(1);
  CHECK_THROWS_WITH(index.search_batch(q, 1, out.data()), Catch::Contains("not finite"));
  CHECK_THROWS(SearchIndex().search(q));

  Database broken = db;
  broken.features.pop_back();
  CHECK_THROWS_WITH(SearchIndex(broken), Catch::Contains("feature values"));
  broken = db;
  broken.searchable.pop_back();
  CHECK_THROWS_WITH(search_brute_force(broken, db.feature(0)), Catch::Contains("searchable"));
}

TEST_CASE("no searchable frames gives no result", "[search]") {
  Database db = test::feature_database(300, FeatureKind::Uniform, 9);
  std::fill(db.searchable.begin(), db.searchable.end(), 0);
  SearchIndex index(db);
  CHECK(index.size() == 0);
  CHECK(index.search(db.feature(0)).frame == -1);
  CHECK(search_brute_force(db, db.feature(0)).frame == -1);
}

TEST_CASE("an excluded range of frames is never returned, and the rest is searched exactly", "[search]") {
  Database db = test::feature_database(3000, FeatureKind::Clustered, 4);
  SearchIndex index(db);
  std::mt19937_64 rng(9);
  for (int i = 0; i < 500; ++i) {
    const int f = static_cast<int>(rng() % db.frames);
    // Every frame's own feature, with that frame and its neighbours excluded (the matcher's rewind window).
    const FrameExclusion ex{std::max(0, f - 60), f + 1};
    const SearchResult ref = search_brute_force(db, db.feature(f), ex);
    const SearchResult got = index.search(db.feature(f), SearchResult{}, ex);
    REQUIRE(ref.frame >= 0);
    REQUIRE_FALSE(ex.contains(ref.frame));
    REQUIRE_FALSE(ex.contains(got.frame));
    REQUIRE(got.cost == Approx(ref.cost).margin(1e-5));
  }
}
