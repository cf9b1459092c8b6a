// Data-parallel PPO on two ranks of 127.0.0.1 (threads of this process): the ranks stay identical,
// and the run is the one-process run of the same envs up to float rounding.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "native/ppo/trainer.h"
#include "native/tasks/task_env.h"
#include "seeded_toy_env.h"
#include "shared/db/database_sources.h"
#include "two_ranks.h"

using namespace mmrl;

namespace {

ppo::PpoConfig toy_config() {
  ppo::PpoConfig c;
  c.num_envs = 16;  // 2 ranks x 8
  c.rollout_steps = 40;
  c.hidden = 32;
  c.total_steps = 16 * 40 * 4;
  c.threads = 1;
  c.seed = 7;
  return c;
}

struct Run {
  std::vector<ppo::IterationStats> stats;
  std::vector<float> weights;
  std::vector<double> norm_mean, norm_var;
  double norm_count = 0;
  int level = 0;
};

Run finish_run(ppo::Trainer& t, std::vector<ppo::IterationStats> stats) {
  Run r;
  r.stats = std::move(stats);
  r.weights = t.flat_parameters();
  r.norm_mean = t.obs_norm().mean;
  r.norm_var = t.obs_norm().var;
  r.norm_count = t.obs_norm().count;
  r.level = t.env().level();
  return r;
}

Run one_process(const ppo::PpoConfig& c) {
  ppo::Trainer t(c, std::make_unique<test::SeededToyEnv>(c.num_envs));
  std::vector<ppo::IterationStats> stats;
  while (!t.finished()) stats.push_back(t.iterate());
  return finish_run(t, stats);
}

// Both ranks' runs of config c (each rank steps num_envs / 2 envs).
std::vector<Run> two_ranks(const ppo::PpoConfig& c) {
  std::vector<Run> runs(2);
  test::on_two_ranks([&](const std::shared_ptr<ppo::Communicator>& comm, int rank) {
    std::unique_ptr<ppo::Trainer> t;
    {
      std::lock_guard<std::mutex> lock(test::construction_lock());
      t = std::make_unique<ppo::Trainer>(c, std::make_unique<test::SeededToyEnv>(ppo::rank_envs(c, 2)), comm);
    }
    std::vector<ppo::IterationStats> stats;
    while (!t->finished()) stats.push_back(t->iterate());
    runs[rank] = finish_run(*t, stats);
  });
  return runs;
}

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(double(a[k]) - double(b[k])));
  return m;
}
double max_abs(const std::vector<float>& a) {
  double m = 0;
  for (float v : a) m = std::max(m, std::abs(double(v)));
  return m;
}

}  // namespace

TEST_CASE("two ranks on loopback train a few iterations and end with identical weights", "[dist][train]") {
  const ppo::PpoConfig c = toy_config();
  const std::vector<Run> runs = two_ranks(c);
  REQUIRE(runs[0].stats.size() == 4);
  REQUIRE(runs[1].stats.size() == 4);
  CHECK(runs[0].weights == runs[1].weights);  // bit for bit
  CHECK(runs[0].norm_mean == runs[1].norm_mean);
  CHECK(runs[0].norm_var == runs[1].norm_var);
  CHECK(runs[0].norm_count == runs[1].norm_count);
  CHECK(runs[0].level == runs[1].level);
  for (size_t i = 0; i < 4; ++i) {  // the statistics cover both ranks' envs
    CHECK(runs[0].stats[i].steps == static_cast<int64_t>(c.num_envs) * c.rollout_steps * (i + 1));
    CHECK(runs[0].stats[i].episodes == runs[1].stats[i].episodes);
    CHECK(runs[0].stats[i].mean_return == runs[1].stats[i].mean_return);
    CHECK(runs[0].stats[i].policy_loss == runs[1].stats[i].policy_loss);
    CHECK(runs[0].stats[i].explained_variance == runs[1].stats[i].explained_variance);
  }
  // The normalizer saw every env's observation of every step.
  CHECK(runs[0].norm_count == Approx(1e-4 + 4.0 * c.num_envs * c.rollout_steps));
}

// What differs between the runs is float rounding in sums taken in another order: the normalizer
// merges two half batches instead of one (double), and the gradient of a minibatch is the sum of
// two ranks' partial gradients (float) instead of one backward pass over all its rows. The envs,
// their seeds, the action noise and the minibatches are the same, so after the first update the
// runs differ by that rounding carried through: the weights, hence the actions, the observations
// and the normalizer, all by a few float ulps (measured: weights ~2e-7 of the largest, the
// normalizer ~5e-8 of its std, after 6 iterations). The bounds are ~100x that; the episode counts
// and successes, being integers, are equal.
TEST_CASE("a 2-rank run with 2 x E envs matches a 1-rank run with the same 2 x E envs and seeds", "[dist][train]") {
  ppo::PpoConfig c = toy_config();
  c.total_steps = 16 * 40 * 6;
  const Run one = one_process(c);
  const std::vector<Run> two = two_ranks(c);
  REQUIRE(one.stats.size() == two[0].stats.size());
  for (size_t i = 0; i < one.stats.size(); ++i) {
    const ppo::IterationStats &a = one.stats[i], &b = two[0].stats[i];
    INFO("iteration " << i + 1);
    CHECK(a.steps == b.steps);
    CHECK(a.episodes == b.episodes);
    CHECK(a.success_ratio == b.success_ratio);
    CHECK(b.mean_return == Approx(a.mean_return).epsilon(1e-4));
    CHECK(b.policy_loss == Approx(a.policy_loss).margin(1e-4));
    CHECK(b.value_loss == Approx(a.value_loss).epsilon(1e-3));
    CHECK(b.approx_kl == Approx(a.approx_kl).margin(1e-4));
    CHECK(b.explained_variance == Approx(a.explained_variance).margin(1e-4));
    CHECK(b.learning_rate == a.learning_rate);
    CHECK(b.level == a.level);
  }
  const double scale = max_abs(one.weights);
  const double diff = max_abs_diff(one.weights, two[0].weights);
  double norm_diff = 0;  // largest over the dims: of the mean in standard deviations, of the variance relative
  for (size_t j = 0; j < one.norm_mean.size(); ++j) {
    norm_diff = std::max(norm_diff, std::abs(two[0].norm_mean[j] - one.norm_mean[j]) / std::sqrt(one.norm_var[j]));
    norm_diff = std::max(norm_diff, std::abs(two[0].norm_var[j] - one.norm_var[j]) / one.norm_var[j]);
  }
  std::printf("2 ranks vs 1: largest weight difference %.3g (largest weight %.3g), normalizer %.3g relative\n", diff,
              scale, norm_diff);
  CHECK(diff <= 1e-5 * scale);
  CHECK(norm_diff <= 1e-6);
  CHECK(two[0].norm_count == one.norm_count);
}

TEST_CASE("the curriculum's level moves on the episodes of both ranks, the same on each", "[dist][train]") {
  ppo::PpoConfig c = toy_config();
  c.total_steps = 16 * 40 * 12;
  const Run one = one_process(c);
  const std::vector<Run> two = two_ranks(c);
  INFO("one process reached level " << one.level);
  CHECK(one.level >= 2);  // the toy task is easy: the curriculum does move
  for (size_t i = 0; i < one.stats.size(); ++i) {
    CHECK(two[0].stats[i].level == one.stats[i].level);
    CHECK(two[1].stats[i].level == one.stats[i].level);
  }
  CHECK(two[0].weights == two[1].weights);
}

TEST_CASE("a fixed world size and seed give the same run twice, and resume across ranks continues exactly",
          "[dist][checkpoint]") {
  const ppo::PpoConfig c = toy_config();
  const std::vector<Run> a = two_ranks(c), b = two_ranks(c);
  CHECK(a[0].weights == b[0].weights);
  for (size_t i = 0; i < a[0].stats.size(); ++i) CHECK(a[0].stats[i].mean_return == b[0].stats[i].mean_return);

  // Two iterations, a checkpoint by rank 0, then fresh trainers: rank 0 loads it, the other takes
  // rank 0's state, two more iterations.
  const std::string path = "dist_resume_test_checkpoint.pt";
  test::on_two_ranks([&](const std::shared_ptr<ppo::Communicator>& comm, int rank) {
    std::unique_ptr<ppo::Trainer> t;
    {
      std::lock_guard<std::mutex> lock(test::construction_lock());
      t = std::make_unique<ppo::Trainer>(c, std::make_unique<test::SeededToyEnv>(8), comm);
    }
    t->iterate();
    t->iterate();
    if (rank == 0) t->save_checkpoint(path);
  });
  std::vector<Run> resumed(2);
  test::on_two_ranks([&](const std::shared_ptr<ppo::Communicator>& comm, int rank) {
    std::unique_ptr<ppo::Trainer> t;
    {
      std::lock_guard<std::mutex> lock(test::construction_lock());
      t = std::make_unique<ppo::Trainer>(c, std::make_unique<test::SeededToyEnv>(8), comm);
    }
    if (rank == 0) t->load_checkpoint(path);
    t->synchronize();
    std::vector<ppo::IterationStats> stats;
    while (!t->finished()) stats.push_back(t->iterate());
    resumed[rank] = finish_run(*t, stats);
  });
  std::remove(path.c_str());
  REQUIRE(resumed[1].stats.size() == 2);
  CHECK(resumed[0].weights == a[0].weights);
  CHECK(resumed[1].weights == a[0].weights);
  CHECK(resumed[1].stats[1].mean_return == a[0].stats[3].mean_return);
}

TEST_CASE("on the plane task, 2 ranks x 16 envs follow 1 rank x 32 envs", "[dist][train][plane]") {
  const Database db = build_default_database(7, 1.0, true);  // small, as the plane training test's
  const SearchIndex index(db);
  ppo::PpoConfig c;
  c.num_envs = 32;
  c.rollout_steps = 32;
  c.total_steps = 32 * 32 * 3;
  c.threads = 1;
  c.seed = 3;
  ppo::Trainer single(c, tasks::make_task_batch("plane", db, index, c.num_envs));
  std::vector<ppo::IterationStats> one;
  while (!single.finished()) one.push_back(single.iterate());
  std::vector<std::vector<ppo::IterationStats>> two(2);
  std::vector<std::vector<float>> weights(2);
  test::on_two_ranks([&](const std::shared_ptr<ppo::Communicator>& comm, int rank) {
    std::unique_ptr<ppo::Trainer> t;
    {
      std::lock_guard<std::mutex> lock(test::construction_lock());
      t = std::make_unique<ppo::Trainer>(c, tasks::make_task_batch("plane", db, index, 16), comm);
    }
    while (!t->finished()) two[rank].push_back(t->iterate());
    weights[rank] = t->flat_parameters();
  });
  CHECK(weights[0] == weights[1]);
  REQUIRE(two[0].size() == one.size());
  // The search picks frames: a rounding-level change of an action could pick another frame and
  // part the runs; on these seeds it does not (same episodes, statistics to rounding).
  for (size_t i = 0; i < one.size(); ++i) {
    INFO("iteration " << i + 1);
    CHECK(two[0][i].episodes == one[i].episodes);
    CHECK(two[0][i].success_ratio == one[i].success_ratio);
    CHECK(two[0][i].mean_return == Approx(one[i].mean_return).epsilon(1e-4));
    CHECK(two[0][i].value_loss == Approx(one[i].value_loss).epsilon(1e-3));
  }
  CHECK(max_abs_diff(single.flat_parameters(), weights[0]) <= 1e-4 * max_abs(single.flat_parameters()));
}
