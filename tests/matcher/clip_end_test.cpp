// Loophole 1 (issue 15): the frozen glide. At a clip's unsearchable tail the forced search returned
// the frame just played; the matcher went back to it on every frame, so the pose held while the
// root glided on at that frame's velocity. A search now never rewinds the playing clip.
#include <catch2/catch.hpp>

#include <vector>

#include "pose_database.h"
#include "shared/db/database_sources.h"
#include "shared/matcher/matcher.h"

using namespace mmrl;

namespace {

// Plays `seconds` from `start`, searching every 0.2 s with frame `ask`'s trajectory as the page
// does (ask < 0: only the matcher's forced searches, as in the envs, which search themselves once
// per step); returns the database frame shown on every played frame.
std::vector<int> play_asking_for(const Database& db, const SearchIndex& index, int start, int ask, float seconds) {
  MatcherConfig c;
  c.search_interval = 0.0f;
  Matcher m(db, index, c);
  m.reset(start, Vec3::Zero(), 0.0f);
  std::vector<int> shown;
  m.set_frame_listener([&](const Matcher& played) { shown.push_back(played.frame()); });
  for (float t = 0; t < seconds; t += 0.2f) {
    if (ask >= 0) m.search_and_transition(db.feature(ask) + feature::kTrajectoryBegin);
    m.advance(0.2f);
  }
  return shown;
}

int held_frames(const std::vector<int>& shown) {
  int held = 0;
  for (size_t i = 1; i < shown.size(); ++i) held += shown[i] == shown[i - 1];
  return held;
}

// Frames of the clip shown again less than `window` frames after they were first shown.
int rewinds(const Database& db, const std::vector<int>& shown, int window) {
  int n = 0;
  for (size_t i = 1; i < shown.size(); ++i)
    n += shown[i] <= shown[i - 1] && shown[i - 1] - shown[i] < window && db.clip_of(shown[i]) == db.clip_of(shown[i - 1]);
  return n;
}

}  // namespace

TEST_CASE("a clip's unsearchable end never holds the frame just played (frozen glide)", "[matcher][loophole]") {
  Database db = test::pose_database();
  // The test database's features repeat every 150 frames; a drift makes clip 0's frames unique,
  // as a real clip's are, so the frame nearest to an unsearchable one is the one before it.
  for (int f = 0; f < db.range_stops[0]; ++f) db.features[static_cast<size_t>(f) * feature::kDims] += 0.01f * f;
  const SearchIndex index(db);
  // Clip 0 is searchable up to frame 339. Played into its tail, the forced search looks for the
  // nearest searchable frame to frame 340: frame 339, just played.
  for (int ask : {-1, 339}) {
    const std::vector<int> shown = play_asking_for(db, index, 320, ask, 3.0f);
    INFO("asking for frame " << ask << "; frames shown at 0.5, 1, 2 s: " << shown[30] << " " << shown[60] << " "
                             << shown[120]);
    CHECK(held_frames(shown) == 0);
    CHECK(rewinds(db, shown, Matcher::kRewindFrames) == 0);
  }
}

TEST_CASE("the demo database's running start end: no glide on a held frame", "[matcher][loophole][default_db]") {
  // The glide the page showed: frame 9539, 61 frames before the end of starts_stops_mirror.
  const Database db = build_default_database(1, 2.0, true);
  const SearchIndex index(db);
  const int clip = 3;
  REQUIRE(db.clip_names[clip] == "starts_stops_mirror");
  const int last = db.range_stops[clip] - 1 - 60;
  REQUIRE(db.searchable[last]);
  REQUIRE(!db.searchable[last + 1]);
  const std::vector<int> shown = play_asking_for(db, index, last - 12, last, 2.0f);
  CHECK(held_frames(shown) == 0);
  CHECK(rewinds(db, shown, Matcher::kRewindFrames) == 0);
}
