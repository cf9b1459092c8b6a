// The matcher's rule for a best match close to the frame playing: 1 to 3 frames ahead in the same clip, it
// keeps playing (a transition there would only stutter); farther ahead it jumps; a frame just behind is
// never taken (Matcher::kRewindFrames: going back replays what was just shown). Decided by
// take_search_result, the path both the matcher's own search and the batched env step take.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "pose_database.h"
#include "shared/matcher/clip_range.h"
#include "shared/matcher/matcher.h"

using namespace mmrl;

namespace {

// A searchable frame f whose clip also holds the searchable frame f + k, and whose features differ from it.
int find_frame(const Database& db, int k) {
  for (int f = 100; f + 100 < db.frames; ++f) {
    if (!db.searchable[f] || !db.searchable[f + k]) continue;
    const FrameRange r = clip_range_of(db, f);
    if (f + k >= r.start && f + k < r.stop && feature_cost(db.feature(f), db.feature(f + k)) > 1e-3f) return f;
  }
  return -1;
}

}  // namespace

TEST_CASE("a best match 1-3 frames ahead in the same clip keeps playing, 4 or more jumps, one behind is never taken",
          "[matcher]") {
  const Database db = test::pose_database();
  const SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0.0f;
  c.transition_cost_bias = 0.0f;  // the frame playing has no advantage: only the adjacency rule keeps it
  for (int k : {1, 2, 3, 4, 6, 10, -2, -5}) {
    const int f = find_frame(db, k);
    REQUIRE(f >= 0);
    INFO("frame " << f << ", best match " << f + k);
    Matcher m(db, index, c);
    m.reset(f, Vec3::Zero(), 0);
    // The query is frame f + k itself: it is the best match anywhere, at cost 0.
    const SearchResult r = m.take_search_result({f + k, 0.0f}, db.feature(f + k));
    if (k < 0) {  // searched again without the frames just played: anything but f + k
      CHECK(r.frame != f + k);
      CHECK(m.frame() != f + k);
    } else if (k <= 3) {
      CHECK(r.frame == f + k);
      CHECK(m.frame() == f);
      CHECK(m.transitions() == 0);
    } else {
      CHECK(m.frame() == f + k);
      CHECK(m.transitions() == 1);
    }
  }
}
