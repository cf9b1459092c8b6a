#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/env/plane_env.h"
#include "shared/env/vec_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

namespace {

std::vector<std::unique_ptr<Env>> plane_envs(int n, PlaneEnvConfig config = {}) {
  std::vector<std::unique_ptr<Env>> envs;
  for (int i = 0; i < n; ++i) envs.push_back(std::make_unique<PlaneEnv>(env_database(), env_index(), config));
  return envs;
}

// Random normalized actions, like an untrained Gaussian policy.
void random_actions(std::mt19937_64& rng, int n, std::vector<float>& out) {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  out.resize(static_cast<size_t>(n) * 12);
  for (float& v : out) v = normal(rng);
}

struct Rollout {
  std::vector<float> obs;
  std::vector<float> rewards;
  std::vector<int> frames;
  std::vector<uint8_t> dones;
};

Rollout rollout(uint64_t seed, int n, int steps, PlaneEnvConfig config = {}) {
  VecEnv vec(plane_envs(n, config), env_index(), seed);
  Rollout r;
  std::vector<float> obs(static_cast<size_t>(n) * vec.observation_size()), actions;
  std::vector<StepInfo> infos(n);
  vec.reset(obs.data());
  r.obs = obs;
  std::mt19937_64 arng(99);
  for (int t = 0; t < steps; ++t) {
    random_actions(arng, n, actions);
    vec.step(actions.data(), obs.data(), infos.data());
    r.obs.insert(r.obs.end(), obs.begin(), obs.end());
    for (int i = 0; i < n; ++i) {
      r.rewards.push_back(infos[i].reward);
      r.dones.push_back(infos[i].done);
      r.frames.push_back(vec.env(i).matcher().frame());
    }
  }
  return r;
}

}  // namespace

TEST_CASE("VecEnv: the same seed gives the same trajectories, another seed others", "[env][vec]") {
  PlaneEnvConfig config;
  config.max_steps = 40;  // several auto-resets inside the rollout
  Rollout a = rollout(42, 6, 90, config);
  Rollout b = rollout(42, 6, 90, config);
  Rollout c = rollout(43, 6, 90, config);
  CHECK(a.obs == b.obs);
  CHECK(a.rewards == b.rewards);
  CHECK(a.frames == b.frames);
  CHECK(a.dones == b.dones);
  CHECK(a.obs != c.obs);
  int dones = 0;
  for (auto d : a.dones) dones += d;
  CHECK(dones >= 12);  // each env finished at least twice
}

TEST_CASE("VecEnv env i behaves like a single env seeded with seed + i", "[env][vec]") {
  const int n = 4, steps = 30;
  const uint64_t seed = 5;
  VecEnv vec(plane_envs(n), env_index(), seed);
  std::vector<float> obs(n * 17), actions;
  std::vector<StepInfo> infos(n);
  vec.reset(obs.data());

  std::vector<std::unique_ptr<PlaneEnv>> singles;
  std::vector<std::mt19937_64> rngs;
  for (int i = 0; i < n; ++i) {
    singles.push_back(std::make_unique<PlaneEnv>(env_database(), env_index()));
    rngs.emplace_back(seed + i);
    singles[i]->reset(rngs[i]);
  }
  std::mt19937_64 arng(1);
  std::vector<float> single_obs(17);
  for (int t = 0; t < steps; ++t) {
    random_actions(arng, n, actions);
    vec.step(actions.data(), obs.data(), infos.data());
    for (int i = 0; i < n; ++i) {
      StepInfo info = singles[i]->step(&actions[i * 12]);
      CHECK(info.reward == infos[i].reward);
      CHECK(singles[i]->matcher().frame() == vec.env(i).matcher().frame());
      singles[i]->observe(single_obs.data());
      CHECK(std::equal(single_obs.begin(), single_obs.end(), obs.begin() + i * 17));
    }
  }
}

TEST_CASE("VecEnv auto-resets: infos report the finished episode, obs the new one", "[env][vec]") {
  PlaneEnvConfig config;
  config.max_steps = 5;
  config.success_radius = 0.0f;
  VecEnv vec(plane_envs(3, config), env_index(), 7);
  std::vector<float> obs(3 * 17), actions(3 * 12, 0.0f), fresh(17);
  std::vector<StepInfo> infos(3);
  vec.reset(obs.data());
  for (int t = 1; t <= 5; ++t) {
    vec.step(actions.data(), obs.data(), infos.data());
    for (int i = 0; i < 3; ++i) {
      CHECK(infos[i].done == (t == 5));
      CHECK(infos[i].timeout == (t == 5));
      auto& env = static_cast<PlaneEnv&>(vec.env(i));
      CHECK(env.steps() == (t == 5 ? 0 : t));
      env.observe(fresh.data());
      CHECK(std::equal(fresh.begin(), fresh.end(), obs.begin() + i * 17));
    }
  }
  CHECK(vec.episodes() == 3);
  CHECK(vec.successes() == 0);
}

TEST_CASE("VecEnv leaves NaN actions out of the search and counts them", "[env][vec]") {
  PlaneEnvConfig config;
  config.success_radius = 0.0f;
  VecEnv vec(plane_envs(4, config), env_index(), 3);
  std::vector<float> obs(4 * 17), actions(4 * 12, 0.0f);
  std::vector<StepInfo> infos(4);
  vec.reset(obs.data());
  actions[1 * 12 + 3] = std::numeric_limits<float>::quiet_NaN();
  actions[3 * 12 + 0] = std::numeric_limits<float>::infinity();
  const int t1 = vec.env(1).matcher().transitions();
  vec.step(actions.data(), obs.data(), infos.data());
  CHECK(vec.invalid_actions() == 2);
  CHECK(infos[1].action_invalid);
  CHECK(infos[3].action_invalid);
  CHECK_FALSE(infos[0].action_invalid);
  CHECK_FALSE(infos[2].action_invalid);
  CHECK(infos[1].reward == 0.0f);
  CHECK(infos[0].reward > 0.0f);
  CHECK(vec.env(1).matcher().transitions() == t1);
  vec.step(actions.data(), obs.data(), infos.data());
  CHECK(vec.invalid_actions() == 4);
}

TEST_CASE("VecEnv refuses an empty set of environments", "[env][vec]") {
  CHECK_THROWS_WITH(VecEnv({}, env_index(), 1), Catch::Contains("at least one"));
}
