#include <catch2/catch.hpp>

#include "pose_database.h"
#include "shared/matcher/matcher.h"

using namespace mmrl;

TEST_CASE("playback steps one database frame per 1/60 s", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0.0f;
  Matcher m(db, index, c);
  m.reset(10, Vec3::Zero(), 0);
  m.advance(0.2f);
  CHECK(m.frame() == 22);
  for (int i = 0; i < 7; ++i) m.advance(1.0f / 140.0f);  // 3 frames, in small uneven steps
  CHECK(m.frame() == 25);
  m.advance(0.0f);
  CHECK(m.frame() == 25);
  CHECK(m.searches() == 0);
}

TEST_CASE("automatic searches run every search_interval", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0.2f;
  c.transition_cost_bias = 1e9f;  // the frame playing always wins: no transitions, no clip end reached
  Matcher m(db, index, c);
  m.reset(0, Vec3::Zero(), 0);
  m.advance(1.0f);
  CHECK(m.searches() == 0);  // no trajectory given yet
  float t[12] = {};
  m.set_trajectory(t);
  m.reset(0, Vec3::Zero(), 0);
  m.set_trajectory(t);
  for (int i = 0; i < 60; ++i) m.advance(1.0f / 60.0f);
  CHECK(m.searches() == 5);
  CHECK(m.transitions() == 0);
  CHECK(m.frame() == 60);
  CHECK(m.search_seconds() > 0.0);
}

TEST_CASE("a clip end forces a search, so playback never runs past it", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0.0f;
  for (bool full : {true, false}) {
    c.full_pose = full;
    Matcher m(db, index, c);
    m.reset(0, Vec3::Zero(), 0);
    int jumps = 0;
    for (int i = 0; i < 60 * 20; ++i) {
      const int before = m.frame();
      m.advance(1.0f / 60.0f);
      // The clip's last, unsearchable second plays on to its last frame; then a search jumps.
      const bool next_in_clip = m.frame() == before + 1 && db.clip_of(m.frame()) == db.clip_of(before);
      REQUIRE((next_in_clip || before == db.range_stops[db.clip_of(before)] - 1));
      jumps += !next_in_clip;
    }
    CHECK(m.searches() >= 20 * 60 / 400);
    CHECK(m.transitions() == m.searches());  // from a clip's last frame every search jumps
    CHECK(jumps == m.transitions());
  }
}

TEST_CASE("search_and_transition uses c of the frame playing and the given t", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  Matcher m(db, index);
  m.reset(450, Vec3::Zero(), 0);
  // Ask for exactly frame 900's trajectory with frame 450's character features.
  const float* target = db.feature(900);
  float q[27];
  m.build_query(target + feature::kTrajectoryBegin, q);
  for (int d = 0; d < 15; ++d) CHECK(q[d] == db.feature(450)[d]);
  for (int d = 15; d < 27; ++d) CHECK(q[d] == target[d]);
  SearchResult r = m.search_and_transition(target + feature::kTrajectoryBegin);
  CHECK(r.frame == search_brute_force(db, q).frame);
  CHECK(m.frame() == r.frame);
  CHECK(m.searches() == 1);
  CHECK(m.transitions() == (r.frame == 450 ? 0 : 1));

  MatcherConfig biased;
  biased.transition_cost_bias = 1e9f;
  Matcher stay(db, index, biased);
  stay.reset(450, Vec3::Zero(), 0);
  SearchResult s = stay.search_and_transition(target + feature::kTrajectoryBegin);
  CHECK(s.frame == 450);
  CHECK(stay.frame() == 450);
  CHECK(stay.transitions() == 0);
}

TEST_CASE("bad input is rejected with a message", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  Matcher m(db, index);
  CHECK_THROWS_WITH(m.reset(db.frames, Vec3::Zero(), 0), Catch::Contains("outside"));
  CHECK_THROWS_WITH(m.transition_to(-1), Catch::Contains("outside"));
  CHECK_THROWS(m.advance(std::nanf("")));
  CHECK_THROWS(m.advance(-1.0f));
  float t[12] = {};
  t[3] = INFINITY;
  CHECK_THROWS_WITH(m.set_trajectory(t), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(m.search_and_transition(t), Catch::Contains("not finite"));

  Database broken = db;
  broken.root_velocities.pop_back();
  CHECK_THROWS_WITH(Matcher(broken, index), Catch::Contains("root_velocities"));
  CHECK_THROWS_WITH(Matcher(db, SearchIndex()), Catch::Contains("index"));
  broken = db;
  broken.hip_positions.clear();
  CHECK_THROWS_WITH(Matcher(broken, index), Catch::Contains("hip_positions"));
  MatcherConfig fast;
  fast.full_pose = false;
  CHECK_NOTHROW(Matcher(broken, index, fast));  // the fast path needs no pose
}
