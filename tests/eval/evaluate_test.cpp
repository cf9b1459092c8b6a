#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "native/eval/baseline_controller.h"
#include "native/eval/evaluate.h"
#include "native/tasks/task_env.h"
#include "shared/anim/rng.h"
#include "shared/db/database_sources.h"

using namespace mmrl;

namespace {

const Database& database() {
  static const Database db = build_default_database(7, 3.0, true);
  return db;
}
const SearchIndex& index() {
  static const SearchIndex i(database());
  return i;
}
eval::EvalResult run_plane(const eval::Controller& c, int episodes, uint64_t seed) {
  auto batch = tasks::make_task_batch("plane", database(), index(), episodes);
  return eval::evaluate(*batch, c, seed, batch->step_seconds());
}

}  // namespace

TEST_CASE("the baseline reaches the target in >= 90% of 50 plane episodes", "[eval][baseline]") {
  const eval::EvalResult r = run_plane(eval::baseline_controller(), 50, 1000);
  INFO("success " << r.success_ratio << " time " << r.time_mean << " +- " << r.time_std << " s, return "
                  << r.mean_return);
  CHECK(r.episodes == 50);
  CHECK(r.success_ratio >= 0.9);
  CHECK(r.time_mean > 0.0);
  CHECK(r.time_mean < 200 * 0.2);
}

TEST_CASE("evaluate: same seed, same episodes for any controller", "[eval]") {
  const eval::EvalResult a = run_plane(eval::baseline_controller(), 8, 77), b = run_plane(eval::baseline_controller(), 8, 77);
  CHECK(a.success == b.success);
  CHECK(a.lengths == b.lengths);
  CHECK(a.mean_return == b.mean_return);

  // The baseline and a random controller start every episode from the same observations.
  auto first_obs = [](std::vector<float>& store, eval::Controller inner) -> eval::Controller {
    return [&store, inner](tasks::BatchEnv& batch, const float* obs, int n, float* actions) {
      if (store.empty()) store.assign(obs, obs + static_cast<size_t>(n) * batch.observation_size());
      inner(batch, obs, n, actions);
    };
  };
  std::mt19937_64 noise(0);
  rng::Normal normal;
  const eval::Controller random = [&](tasks::BatchEnv&, const float*, int n, float* actions) {
    for (int k = 0; k < n * 12; ++k) actions[k] = normal(noise);
  };
  std::vector<float> starts_baseline, starts_random;
  const eval::EvalResult base = run_plane(first_obs(starts_baseline, eval::baseline_controller()), 5, 9);
  const eval::EvalResult rand = run_plane(first_obs(starts_random, random), 5, 9);
  REQUIRE(starts_baseline.size() == 5 * 17);
  CHECK(starts_baseline == starts_random);
  CHECK(base.mean_return > rand.mean_return);
}
