// Defaults that degrade gracefully on a shared machine: torch runs on one thread unless asked (with two
// and the other core busy, training ran 40x slower: docs/RELIABILITY.md), and thread counts are bounded.
#include <catch2/catch.hpp>

#include <torch/torch.h>

#include "native/ppo/ppo_config.h"
#include "native/ppo/trainer.h"
#include "toy_env.h"

using namespace mmrl;

TEST_CASE("the trainer runs torch on one thread by default, on more only when asked", "[ppo][threads]") {
  ppo::PpoConfig c;
  c.num_envs = 4;
  c.rollout_steps = 8;
  c.total_steps = 32;
  CHECK(c.torch_threads == 1);
  {
    ppo::Trainer t(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
    CHECK(torch::get_num_threads() == 1);
  }
  c.torch_threads = 2;
  {
    ppo::Trainer t(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
    CHECK(torch::get_num_threads() == 2);
  }
  c.torch_threads = 1;
  ppo::Trainer back(c, std::make_unique<test::ToyGoalEnv>(c.num_envs));
  CHECK(torch::get_num_threads() == 1);
  c.torch_threads = 1000;
  CHECK_THROWS_WITH(ppo::validate(c), Catch::Contains("torch_threads must be in 1..64"));
  c.torch_threads = 1;
  c.threads = 100000;
  CHECK_THROWS_WITH(ppo::validate(c), Catch::Contains("threads must be in 1..64"));
}
