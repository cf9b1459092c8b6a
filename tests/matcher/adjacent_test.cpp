// The matcher's rule for a best match close to the frame playing: 1 to 3 frames away in the same clip, it
// keeps playing (a transition there would only stutter); farther, or in another clip, it jumps.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "pose_database.h"
#include "shared/matcher/clip_range.h"
#include "shared/matcher/matcher.h"

using namespace mmrl;

namespace {

// A frame f and an offset k for which the query [c of f, t of f + k] finds exactly f + k.
bool find_case(const Database& db, int k, int* out_f) {
  for (int f = 100; f + 100 < db.frames; f += 7) {
    if (!db.searchable[f] || !db.searchable[f + k]) continue;
    const FrameRange r = clip_range_of(db, f);
    if (f + k < r.start || f + k >= r.stop) continue;
    float q[feature::kDims];
    for (int d = 0; d < feature::kDims; ++d) q[d] = d < feature::kTrajectoryBegin ? db.feature(f)[d] : db.feature(f + k)[d];
    if (search_brute_force(db, q).frame == f + k) {
      *out_f = f;
      return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("a best match 1-3 frames away in the same clip keeps playing; 4 or more jumps", "[matcher]") {
  const Database db = test::pose_database();
  const SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0.0f;
  c.transition_cost_bias = 0.0f;  // the frame playing has no advantage: only the adjacency rule keeps it
  int tested_near = 0, tested_far = 0;
  for (int k : {1, 2, 3, -2, 4, 6, -5}) {
    int f = -1;
    if (!find_case(db, k, &f)) continue;
    INFO("frame " << f << ", best match " << f + k);
    Matcher m(db, index, c);
    m.reset(f, Vec3::Zero(), 0);
    const SearchResult r = m.search_and_transition(db.feature(f + k) + feature::kTrajectoryBegin);
    REQUIRE(r.frame == f + k);
    if (std::abs(k) <= 3) {
      CHECK(m.frame() == f);
      CHECK(m.transitions() == 0);
      ++tested_near;
    } else {
      CHECK(m.frame() == f + k);
      CHECK(m.transitions() == 1);
      ++tested_far;
    }
  }
  CHECK(tested_near >= 2);
  CHECK(tested_far >= 1);
}
