// Issue 15: an env's step (the batched path the trainer, the evaluator and the page play: search
// elsewhere, then start_step) decides as the matcher's own search does. Before, it transitioned to
// any frame the search returned: a frame just played (a rewind: the frozen glide) or one a few
// frames ahead in the clip playing (a needless transition).
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/anim/rng.h"
#include "shared/db/features.h"
#include "shared/env/plane_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

TEST_CASE("an env step takes the frame the matcher's own search takes", "[env][plane][loophole]") {
  const Database& db = env_database();
  PlaneEnv env(db, env_index());
  MatcherConfig own = env.matcher().config();
  Matcher m(db, env_index(), own);
  std::mt19937_64 rng(11);
  env.reset(rng);
  m.reset(env.matcher().frame(), env.matcher().root_position(), env.matcher().root_yaw());
  int adjacent_asks = 0;
  for (int step = 0; step < 300; ++step) {
    // Half the steps ask for the trajectory of a frame 2 ahead in the clip playing (the best frame
    // is then next to the one playing), the others for a random frame's.
    const int f = env.matcher().frame();
    const bool ahead = rng::index(rng, 2) == 0 && f + 2 < db.frames && db.searchable[f + 2] &&
                       db.clip_of(f + 2) == db.clip_of(f);
    const int ask = ahead ? f + 2 : rng::index(rng, db.frames);
    adjacent_asks += ahead;
    const float* t = db.feature(ask) + feature::kTrajectoryBegin;
    std::vector<float> action(t, t + feature::kTrajectoryDims);
    env.step(action.data());
    m.search_and_transition(action.data());
    m.advance(env.step_seconds());
    INFO("step " << step << " asking for frame " << ask);
    REQUIRE(env.matcher().frame() == m.frame());
    REQUIRE(env.matcher().transitions() == m.transitions());
  }
  CHECK(adjacent_asks > 50);
}
