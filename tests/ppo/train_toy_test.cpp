#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "native/eval/evaluate.h"
#include "native/ppo/trainer.h"
#include "toy_env.h"

using namespace mmrl;

namespace {

ppo::PpoConfig toy_config() {
  ppo::PpoConfig c;
  c.num_envs = 16;
  c.rollout_steps = 40;
  c.hidden = 32;
  c.total_steps = 16 * 40 * 30;
  c.threads = 1;
  c.seed = 7;
  return c;
}

double eval_success(const eval::Controller& controller) {
  test::ToyGoalEnv eval_env(100);
  return eval::evaluate(eval_env, controller, 99, 0.2f).success_ratio;
}

}  // namespace

TEST_CASE("PPO learns the toy goal task far better than a random policy", "[ppo][train]") {
  ppo::PpoConfig c = toy_config();
  ppo::Trainer trainer(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
  ppo::IterationStats first, last;
  while (!trainer.finished()) {
    last = trainer.iterate();
    if (last.iteration == 1) first = last;
  }
  CHECK(last.steps == c.total_steps);
  CHECK(last.mean_return > first.mean_return);

  std::mt19937_64 rng(5);
  std::normal_distribution<float> nd(0.0f, 1.0f);
  const double random = eval_success([&](tasks::BatchEnv&, const float*, int n, float* a) {
    for (int k = 0; k < n * 12; ++k) a[k] = nd(rng);
  });
  const double trained = eval_success([&](tasks::BatchEnv&, const float* obs, int n, float* a) {
    trainer.act_mean(obs, n, a);
  });
  INFO("random " << random << ", trained " << trained);
  CHECK(trained >= 0.9);
  CHECK(trained > random + 0.5);
}

TEST_CASE("same seed and threads give the same curve", "[ppo][train]") {
  ppo::PpoConfig c = toy_config();
  c.total_steps = 16 * 40 * 3;
  auto run = [&] {
    ppo::Trainer t(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
    std::vector<double> curve;
    while (!t.finished()) curve.push_back(t.iterate().mean_return);
    return std::make_pair(curve, t.flat_parameters());
  };
  const auto a = run(), b = run();
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
}

TEST_CASE("resume from a checkpoint continues exactly", "[ppo][checkpoint]") {
  ppo::PpoConfig c = toy_config();
  c.total_steps = 16 * 40 * 4;
  const std::string path = "ppo_resume_test_checkpoint.pt";

  ppo::Trainer straight(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
  std::vector<double> straight_curve;
  for (int i = 0; i < 4; ++i) straight_curve.push_back(straight.iterate().mean_return);

  std::vector<double> resumed_curve;
  {
    ppo::Trainer first(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
    for (int i = 0; i < 2; ++i) resumed_curve.push_back(first.iterate().mean_return);
    first.save_checkpoint(path);
  }
  ppo::PpoConfig other_seed = c;
  other_seed.seed = 123;  // the checkpoint, not the constructor, decides the state
  CHECK_THROWS_WITH(ppo::Trainer(other_seed, std::make_unique<test::ToyGoalEnv>(c.num_envs)).load_checkpoint(path),
                    Catch::Contains("different config"));
  ppo::Trainer resumed(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
  resumed.load_checkpoint(path);
  CHECK(resumed.iteration() == 2);
  CHECK(resumed.global_step() == 2 * 16 * 40);
  while (!resumed.finished()) resumed_curve.push_back(resumed.iterate().mean_return);

  CHECK(resumed_curve == straight_curve);
  CHECK(resumed.flat_parameters() == straight.flat_parameters());
  std::remove(path.c_str());
}

TEST_CASE("init_from starts a new run from another run's policy", "[ppo][checkpoint]") {
  ppo::PpoConfig c = toy_config();
  c.total_steps = 16 * 40 * 3;
  const std::string path = "ppo_init_test_checkpoint.pt";
  ppo::Trainer source(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
  for (int i = 0; i < 3; ++i) source.iterate();
  source.save_checkpoint(path);

  ppo::PpoConfig fine = c;  // another config: what carries over is the policy, not the run
  fine.seed = 99;
  fine.learning_rate = 3e-4f;
  fine.teacher_labels = 7;
  ppo::Trainer tuned(fine, std::make_unique<test::ToyGoalEnv>(fine.num_envs));
  tuned.init_from(path);
  CHECK(tuned.iteration() == 0);
  CHECK(tuned.global_step() == 0);
  CHECK(tuned.flat_parameters() == source.flat_parameters());
  test::ToyGoalEnv probe(8);
  std::vector<float> obs(8 * probe.observation_size()), a(8 * 12), b(8 * 12);
  probe.reset(1, obs.data());
  source.act_mean(obs.data(), 8, a.data());  // the normalizer came along too
  tuned.act_mean(obs.data(), 8, b.data());
  CHECK(a == b);
  while (!tuned.finished()) tuned.iterate();  // and it trains on from there
  CHECK(tuned.global_step() == fine.total_steps);
  CHECK(tuned.flat_parameters() != source.flat_parameters());

  ppo::PpoConfig wider = c;
  wider.hidden = 64;
  ppo::Trainer other(wider, std::make_unique<test::ToyGoalEnv>(wider.num_envs));
  CHECK_THROWS_WITH(other.init_from(path), Catch::Contains("differs from this config's"));
  std::remove(path.c_str());
}

TEST_CASE("a corrupt checkpoint is refused", "[ppo][checkpoint]") {
  const std::string path = "ppo_corrupt_checkpoint.pt";
  { std::ofstream(path) << "not a checkpoint"; }
  ppo::PpoConfig c = toy_config();
  ppo::Trainer t(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
  CHECK_THROWS_WITH(t.load_checkpoint(path), Catch::Contains("unreadable"));
  std::remove(path.c_str());
}
