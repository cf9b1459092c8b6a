#include <catch2/catch.hpp>

#include <random>

#include "native/eval/evaluate.h"
#include "native/tasks/task_env.h"
#include "native/ppo/trainer.h"
#include "shared/db/database_sources.h"

using namespace mmrl;

TEST_CASE("a short PPO run on the plane task beats a random policy by far", "[ppo][train][plane]") {
  const Database db = build_default_database(7, 1.0, true);  // small: the test stays fast
  const SearchIndex index(db);
  ppo::PpoConfig c;
  c.num_envs = 32;
  c.rollout_steps = 32;
  c.total_steps = 32 * 32 * 16;
  c.threads = 1;
  c.seed = 3;
  ppo::Trainer trainer(c, tasks::make_task_batch("plane", db, index, c.num_envs));
  while (!trainer.finished()) trainer.iterate();

  auto eval_env = tasks::make_task_batch("plane", db, index, 50);
  std::mt19937_64 rng(5);
  std::normal_distribution<float> nd(0.0f, 1.0f);
  const eval::EvalResult random = eval::evaluate(*eval_env, [&](tasks::BatchEnv&, const float*, int n, float* a) {
    for (int k = 0; k < n * 12; ++k) a[k] = nd(rng);
  }, 77, eval_env->step_seconds());
  const eval::EvalResult trained = eval::evaluate(*eval_env, [&](tasks::BatchEnv&, const float* obs, int n, float* a) {
    trainer.act_mean(obs, n, a);
  }, 77, eval_env->step_seconds());
  INFO("random: success " << random.success_ratio << " return " << random.mean_return << "; trained: success "
                          << trained.success_ratio << " return " << trained.mean_return);
  CHECK(trained.success_ratio >= random.success_ratio + 0.4);
  CHECK(trained.mean_return > 2 * random.mean_return);
}
