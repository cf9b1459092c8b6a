// Issue 15, settling on real mocap: a stop take ends soon after the person comes to rest (CMU's stop
// takes 0.2-0.4 s after it), so its rest lies in the clip's unsearchable last second. A search made
// there could not keep the frame playing, so every step's search left the stop for the decelerating
// part of another one and the character never came to rest. Now a clip that ends at rest can be
// played into its rest.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "shared/db/database_sources.h"
#include "shared/db/rest.h"
#include "shared/matcher/matcher.h"
#include "test_paths.h"

using namespace mmrl;

namespace {

struct Shown {
  std::vector<int> frames;
  std::vector<float> speeds;  // m/s, ground speed of the root between played frames
};

// Plays `seconds` from `start`, searching every 0.2 s (an env step) with `trajectory12`.
Shown play_searching(const Database& db, const SearchIndex& index, int start, const float* trajectory12,
                     float seconds) {
  MatcherConfig c;
  c.search_interval = 0.0f;
  Matcher m(db, index, c);
  m.reset(start, Vec3::Zero(), 0.0f);
  Shown s;
  Vec3 prev = m.root_position();
  m.set_frame_listener([&](const Matcher& played) {
    const Vec3 d = played.root_position() - prev;
    prev = played.root_position();
    s.frames.push_back(played.frame());
    s.speeds.push_back(std::hypot(d.x(), d.z()) * db.fps);
  });
  for (float t = 0; t < seconds; t += 0.2f) {
    m.search_and_transition(trajectory12);
    m.advance(0.2f);
  }
  return s;
}

// The longest stretch of played frames slower than `speed`, in seconds.
float longest_rest(const Shown& s, float speed, float fps) {
  int best = 0, run = 0;
  for (float v : s.speeds) best = std::max(best, run = v < speed ? run + 1 : 0);
  return best / fps;
}

}  // namespace

TEST_CASE("a real stop take that ends at rest plays into its rest under a stand-still query", "[matcher][loophole]") {
  // CMU 16_33 (slow walk, stop) with a walk and their mirrors: the rest frames lie past the last searchable one.
  const std::string dir = test::source_dir() + "/data/cmu/cmu16/";
  const Database db = build_database_from_bvh({dir + "16_33.bvh", dir + "16_15.bvh"});
  const SearchIndex index(db);
  const int clip = 0;
  REQUIRE(db.clip_names[clip] == "16_33");
  const int stop = db.range_stops[clip], last = stop - 1;
  int last_searchable = stop - 1;
  while (!db.searchable[last_searchable]) --last_searchable;
  auto ground_speed = [&](int f) { return std::hypot(db.root_velocities[f].x(), db.root_velocities[f].z()); };
  REQUIRE(ground_speed(last_searchable) > 0.5f);  // still walking where the searchable part ends
  REQUIRE(ground_speed(last) < kRestSpeed);
  // The stand-still query: the last frame's trajectory (the future clamped there: no motion, facing on).
  const float* stand = db.feature(last) + feature::kTrajectoryBegin;

  const Shown s = play_searching(db, index, last_searchable - 10, stand, 2.0f);
  INFO("frames shown at 0.5, 1, 1.5 s: " << s.frames[30] << " " << s.frames[60] << " " << s.frames[90]
                                         << "; clip 16_33 is [" << db.range_starts[clip] << ", " << stop << ")");
  // Before: the first search in the tail left it for the mirrored take's deceleration (frames 455,
  // 461 at 1 and 1.5 s), again and again, and the rest was never played.
  CHECK(longest_rest(s, kRestSpeed, db.fps) >= 0.35f);
  CHECK(std::find(s.frames.begin(), s.frames.end(), last) != s.frames.end());  // played to its end
  int held = 0;
  for (size_t i = 1; i < s.frames.size(); ++i) held += s.frames[i] == s.frames[i - 1];
  CHECK(held == 0);  // the clip's last frame is not kept: no frozen pose at the end
}

TEST_CASE("keepable: searchable frames, and the tail of a clip that ends at rest except its last frame", "[matcher]") {
  const std::string dir = test::source_dir() + "/data/cmu/cmu16/";
  const Database db = build_database_from_bvh({dir + "16_33.bvh", dir + "16_15.bvh"});
  const SearchIndex index(db);
  const Matcher m(db, index);
  for (int c = 0; c < static_cast<int>(db.clip_names.size()); ++c) {
    INFO(db.clip_names[c]);
    const int last = db.range_stops[c] - 1;
    const bool rests = db.clip_names[c].rfind("16_33", 0) == 0;  // 16_15 is a walk: it ends mid-stride
    REQUIRE(!db.searchable[last - 1]);
    CHECK(m.keepable(db.range_starts[c]));
    CHECK(m.keepable(last - 1) == rests);
    CHECK(!m.keepable(last));
  }
}
