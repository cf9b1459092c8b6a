#include <catch2/catch.hpp>

#include <random>

#include "shared/db/database_sources.h"
#include "shared/matcher/matcher.h"
#include "shared/search/search_benchmark.h"

using namespace mmrl;

TEST_CASE("on the synthesized default database: exact search, smooth matched playback", "[matcher][default_db]") {
  const Database db = build_default_database(1, 1.0, true);
  SearchIndex index(db);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    float q[27];
    realistic_query(db, rng, q);
    REQUIRE(std::abs(index.search(q).cost - search_brute_force(db, q).cost) <= 1e-5f);
  }
  // Search every 0.2 s with other frames' trajectories: joints never jump.
  Matcher m(db, index);
  m.reset(100, Vec3::Zero(), 0);
  float worst = 0;
  for (int step = 0; step < 600; ++step) {
    if (step % 12 == 0) {
      int f = static_cast<int>(rng() % db.frames);
      m.set_trajectory(db.feature(f) + feature::kTrajectoryBegin);
    }
    auto before = m.world_positions();
    m.advance(1.0f / 60.0f);
    for (size_t j = 0; j < before.size(); ++j) worst = std::max(worst, (m.world_positions()[j] - before[j]).norm());
  }
  // Plain playback (no searches) of stretches of the same data sets the scale of normal movement.
  MatcherConfig plain_config;
  plain_config.search_interval = 0;
  Matcher plain(db, index, plain_config);
  float normal = 0;
  for (int start = 0; start + 200 < db.frames; start += 97) {
    if (!db.searchable[start]) continue;
    plain.reset(start, Vec3::Zero(), 0);
    for (int i = 0; i < 30; ++i) {
      auto before = plain.world_positions();
      plain.advance(1.0f / 60.0f);
      for (size_t j = 0; j < before.size(); ++j)
        normal = std::max(normal, (plain.world_positions()[j] - before[j]).norm());
    }
  }
  INFO("worst joint movement per frame " << worst << " m, plain playback " << normal << " m");
  CHECK(m.transitions() > 10);
  CHECK(worst < 1.5f * normal);
}
