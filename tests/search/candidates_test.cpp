#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "shared/db/database_sources.h"
#include "shared/search/candidates.h"

using namespace mmrl;

namespace {
const Database& db() {
  static const Database d = build_default_database(4, 1.0f, true);
  return d;
}
std::vector<float> query_near(int frame, uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<float> n(0.0f, 0.3f);
  std::vector<float> q(db().feature(frame), db().feature(frame) + 27);
  for (float& v : q) v += n(g);
  return q;
}
}  // namespace

TEST_CASE("candidates: the first is the search's best, costs ascend and split into blocks", "[search][candidates]") {
  for (uint64_t s = 0; s < 10; ++s) {
    const std::vector<float> q = query_near(static_cast<int>(s * 331 % db().frames), s);
    const std::vector<Candidate> c = best_candidates(db(), q.data(), 6, 20);
    REQUIRE(c.size() == 6u);
    CHECK(c[0].frame == search_brute_force(db(), q.data()).frame);
    for (size_t i = 0; i < c.size(); ++i) {
      CHECK(c[i].cost == feature_cost(db().feature(c[i].frame), q.data()));
      float sum = 0;
      for (float b : c[i].blocks) sum += b;
      CHECK(sum == Approx(c[i].cost).epsilon(1e-5));
      if (i) CHECK(c[i].cost >= c[i - 1].cost);
      for (size_t k = 0; k < i; ++k)
        if (db().clip_of(c[i].frame) == db().clip_of(c[k].frame)) CHECK(std::abs(c[i].frame - c[k].frame) >= 20);
    }
  }
}

TEST_CASE("candidates: without a gap they are the k nearest frames", "[search][candidates]") {
  const std::vector<float> q = query_near(900, 3);
  const std::vector<Candidate> c = best_candidates(db(), q.data(), 5, 0);
  std::vector<float> costs;
  for (int f = 0; f < db().frames; ++f)
    if (db().searchable[f]) costs.push_back(feature_cost(db().feature(f), q.data()));
  std::sort(costs.begin(), costs.end());
  for (int i = 0; i < 5; ++i) CHECK(c[i].cost == costs[i]);
}

TEST_CASE("candidates: bad queries and k are refused", "[search][candidates]") {
  std::vector<float> q(27, 0.0f);
  CHECK_THROWS_AS(best_candidates(db(), q.data(), 0, 10), std::invalid_argument);
  q[4] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_AS(best_candidates(db(), q.data(), 3, 10), std::invalid_argument);
}
