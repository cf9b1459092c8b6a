#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/env/action_codec.h"
#include "shared/env/planner.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;
using mmrl::test::blocked_scene;
using mmrl::test::disc;

namespace {

template <class Act>
StepInfo run(ObstacleEnv& env, Act act) {
  StepInfo info;
  float a[ActionLayout::kSize];
  for (int k = 0; k < 150 && !info.done; ++k) {
    act(env, a);
    info = env.step(a);
  }
  return info;
}

}  // namespace

TEST_CASE("a copied obstacle env is an independent world", "[env][obstacles]") {
  ObstacleEnv original = blocked_scene();
  ObstacleEnv copy = original;
  std::vector<float> a(original.observation_size()), b(copy.observation_size());
  original.observe(a.data());
  copy.observe(b.data());
  CHECK(a == b);
  // Emptying the original must not reach the copy (its spatial hash is its own).
  original.set_scene({}, original.goal());
  copy.observe(b.data());
  CHECK(b == a);
  original.observe(a.data());
  CHECK(a != b);
}

TEST_CASE("planner: walks round a disc the straight-line baseline walks into", "[env][planner]") {
  ObstacleEnv straight = blocked_scene();
  const StepInfo base = run(straight, [](ObstacleEnv& e, float* a) { baseline_action(e.matcher(), e.goal(), {}, a); });
  CHECK(base.collision);

  ObstacleEnv planned = blocked_scene();
  const StepInfo info = run(planned, [](ObstacleEnv& e, float* a) { planner_action(e, PlannerConfig{}, a); });
  CHECK(info.success);
  CHECK_FALSE(info.collision);
}

TEST_CASE("planner: steps aside from a disc coming at the character", "[env][planner]") {
  auto scene = [] {
    ObstacleEnv env = blocked_scene();
    // The goal is 5 m ahead; a disc comes head-on along the character's line at 1.5 m/s, so walking
    // straight meets it about 3.5 m out, well before the goal.
    env.set_scene({disc(Vec2(0.0f, 7.5f), 0.5f, Vec2(0.0f, -1.5f))}, Vec3(0.0f, 0.0f, 5.0f));
    return env;
  };
  ObstacleEnv straight = scene();
  CHECK(run(straight, [](ObstacleEnv& e, float* a) { baseline_action(e.matcher(), e.goal(), {}, a); }).collision);
  ObstacleEnv planned = scene();
  const StepInfo info = run(planned, [](ObstacleEnv& e, float* a) { planner_action(e, PlannerConfig{}, a); });
  CHECK_FALSE(info.collision);
  CHECK(info.success);
}

TEST_CASE("planner config errors are reported", "[env][planner]") {
  ObstacleEnv env = blocked_scene();
  float a[ActionLayout::kSize];
  PlannerConfig c;
  c.horizon = 0;
  CHECK_THROWS_AS(planner_action(env, c, a), std::invalid_argument);
  c = PlannerConfig{};
  c.speeds.clear();
  c.stop_candidate = false;
  CHECK_THROWS_AS(planner_action(env, c, a), std::invalid_argument);
  c = PlannerConfig{};
  c.momentum = 1.0f;  // would outweigh a success
  CHECK_THROWS_AS(planner_action(env, c, a), std::invalid_argument);
}

TEST_CASE("planner with momentum still walks round the disc", "[env][planner]") {
  ObstacleEnv planned = blocked_scene();
  PlannerConfig c;
  c.momentum = 0.6f;
  const StepInfo info = run(planned, [&](ObstacleEnv& e, float* a) { planner_action(e, c, a); });
  CHECK(info.success);
}

