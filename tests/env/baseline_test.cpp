#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <memory>
#include <random>

#include "env_fixture.h"
#include "shared/env/action_codec.h"
#include "shared/env/baseline.h"
#include "shared/env/evaluate.h"
#include "shared/env/plane_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

namespace {
EnvFactory plane_factory(PlaneEnvConfig config = {}) {
  return [config] { return std::make_unique<PlaneEnv>(env_database(), env_index(), config); };
}
}  // namespace

TEST_CASE("baseline trajectory heads for the goal and turns towards it", "[env][baseline]") {
  PlaneEnv env(env_database(), env_index());
  std::mt19937_64 rng(2);
  env.reset(rng);
  float action[12], raw[12];
  // Goal 4 m to the character's left (+X local).
  env.set_goal(env.matcher().to_world(Vec3(4.0f, 0.0f, 0.0f)));
  baseline_action(env.matcher(), env.goal(), BaselineConfig{}, action);
  decode_action(env_database(), action, raw);
  CHECK(raw[4] > 0.3f);         // +60 position went left
  CHECK(raw[4] > raw[0]);       // and further than +20
  CHECK(raw[10] > 0.5f);        // +60 facing mostly left
  for (int i = 0; i < 3; ++i)   // facings are unit vectors
    CHECK(std::hypot(raw[6 + 2 * i], raw[7 + 2 * i]) == Approx(1.0f).margin(1e-3));

  // Goal at the root: the trajectory stays near it.
  env.set_goal(env.matcher().root_position());
  baseline_action(env.matcher(), env.goal(), BaselineConfig{}, action);
  decode_action(env_database(), action, raw);
  const Vec3 v = env_database().root_velocities[env.matcher().frame()];
  CHECK(std::hypot(raw[4], raw[5]) < std::hypot(v.x(), v.z()) * 0.5f + 0.05f);
}

TEST_CASE("baseline reaches the target in >= 90% of 50 plane episodes", "[env][baseline]") {
  EvalStats s = evaluate_controller(baseline_policy(), plane_factory(), 50, 1000);
  INFO("success " << s.success_ratio << " time " << s.mean_time_to_target << " +- " << s.std_time_to_target
                  << " s, return " << s.mean_return);
  CHECK(s.episodes == 50);
  CHECK(s.success_ratio >= 0.9f);
  CHECK(s.invalid_actions == 0);
  CHECK(s.mean_time_to_target > 0.0f);
  CHECK(s.mean_time_to_target < 200 * 0.2f);
}

TEST_CASE("evaluate: same seed, same episodes for any policy", "[env][baseline]") {
  EvalStats a = evaluate_controller(baseline_policy(), plane_factory(), 8, 77);
  EvalStats b = evaluate_controller(baseline_policy(), plane_factory(), 8, 77);
  CHECK(a.success_ratio == b.success_ratio);
  CHECK(a.mean_return == b.mean_return);
  CHECK(a.mean_time_to_target == b.mean_time_to_target);

  // Baseline and a random obs-only policy start every episode from the same observation.
  std::vector<float> starts_baseline, starts_random;
  auto first_obs = [](std::vector<float>& store, EnvPolicy inner) -> EnvPolicy {
    return [&store, inner](const Env& env, const float* obs, float* action) {
      if (static_cast<const PlaneEnv&>(env).steps() == 0) store.insert(store.end(), obs, obs + 17);
      inner(env, obs, action);
    };
  };
  std::mt19937_64 noise(0);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  EnvPolicy random = [&](const Env&, const float*, float* action) {
    for (int i = 0; i < 12; ++i) action[i] = normal(noise);
  };
  EvalStats base = evaluate_controller(first_obs(starts_baseline, baseline_policy()), plane_factory(), 5, 9);
  EvalStats rand = evaluate_controller(first_obs(starts_random, random), plane_factory(), 5, 9);
  REQUIRE(starts_baseline.size() == 5 * 17);
  CHECK(starts_baseline == starts_random);
  CHECK(base.mean_return > rand.mean_return);

  // The obs-only entry point runs the same episodes.
  EvalStats zero = evaluate([](const float*, float* action) { std::fill(action, action + 12, 0.0f); },
                            plane_factory(), 3, 9);
  CHECK(zero.episodes == 3);
}

TEST_CASE("evaluate refuses bad arguments", "[env][baseline]") {
  CHECK_THROWS_WITH(evaluate_controller(baseline_policy(), plane_factory(), 0, 1), Catch::Contains("episodes"));
}
