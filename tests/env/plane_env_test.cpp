#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "env_fixture.h"
#include "shared/db/features.h"
#include "shared/env/plane_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;
using mmrl::test::MeasuredStep;
using mmrl::test::step_measuring_terms;

namespace {
constexpr float kPi = 3.14159265358979f;

// A valid action: the trajectory of the frame now playing (keeps doing what it does).
std::vector<float> current_trajectory(const PlaneEnv& env) {
  const float* f = env.matcher().current_feature();
  return std::vector<float>(f + feature::kTrajectoryBegin, f + feature::kDims);
}
}  // namespace

TEST_CASE("reset: searchable start frame at the origin, goal in the area and far enough", "[env][plane]") {
  PlaneEnvConfig config;
  PlaneEnv env(env_database(), env_index(), config);
  REQUIRE(env.observation_size() == 17);
  std::vector<float> yaws;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    std::mt19937_64 rng(seed);
    env.reset(rng);
    const int f = env.matcher().frame();
    CHECK(env_database().searchable[f]);
    CHECK(env.matcher().root_position().norm() < 1e-5f);
    CHECK(env.steps() == 0);
    const Vec3 g = env.goal();
    CHECK(std::abs(g.x()) <= 0.5f * config.goal_area);
    CHECK(std::abs(g.z()) <= 0.5f * config.goal_area);
    CHECK(g.y() == 0.0f);
    CHECK(g.norm() >= config.goal_min_distance);
    yaws.push_back(env.matcher().root_yaw());
  }
  // Random heading: spread over the circle, not one value.
  int left = 0;
  for (float y : yaws) left += y > 0.0f;
  CHECK(left > 25);
  CHECK(left < 75);
}

TEST_CASE("observation: c is the playing frame's character feature, g the goal in the root frame", "[env][plane]") {
  PlaneEnvConfig config;
  config.goal_obs_scale = 0.25f;
  PlaneEnv env(env_database(), env_index(), config);
  std::mt19937_64 rng(3);
  env.reset(rng);
  const int f = env.matcher().frame();

  env.matcher().reset(f, Vec3::Zero(), 0.0f);
  env.set_goal(Vec3(1.0f, 0.0f, 3.0f));
  CHECK(env.goal_local().x() == Approx(1.0f).margin(1e-5));
  CHECK(env.goal_local().y() == Approx(3.0f).margin(1e-5));

  // Turn the root 90 degrees (now facing world +X): its left (+X local) is world -Z, so the
  // same world goal is 1 m ahead and 3 m to the right: local (-3, 1).
  env.matcher().reset(f, Vec3::Zero(), 0.5f * kPi);
  CHECK(env.goal_local().x() == Approx(-3.0f).margin(1e-5));
  CHECK(env.goal_local().y() == Approx(1.0f).margin(1e-5));

  std::vector<float> obs(env.observation_size());
  env.observe(obs.data());
  for (int i = 0; i < 15; ++i) CHECK(obs[i] == env.matcher().current_feature()[i]);
  CHECK(obs[15] == Approx(-3.0f * 0.25f).margin(1e-5));
  CHECK(obs[16] == Approx(1.0f * 0.25f).margin(1e-5));

  // Moving the root moves the goal in its frame the other way.
  env.matcher().reset(f, Vec3(1.0f, 0.0f, 1.0f), 0.0f);
  CHECK(env.goal_local().x() == Approx(0.0f).margin(1e-5));
  CHECK(env.goal_local().y() == Approx(2.0f).margin(1e-5));
}

TEST_CASE("reward is exp(-distance) after the step", "[env][plane]") {
  PlaneEnvConfig config;
  config.success_radius = 0.0f;
  PlaneEnv env(env_database(), env_index(), config);
  std::mt19937_64 rng(11);
  env.reset(rng);
  for (int i = 0; i < 10; ++i) {
    auto a = current_trajectory(env);
    StepInfo info = env.step(a.data());
    const float d = env.goal_local().norm();
    CHECK(info.reward == Approx(std::exp(-d)).epsilon(1e-5));
    CHECK_FALSE(info.done);
    CHECK_FALSE(info.action_invalid);
    CHECK(env.steps() == i + 1);
  }
}

TEST_CASE("success: inside success_radius ends the episode with the bonus", "[env][plane]") {
  // One step from the same start, measure the distance reached, then place the radius either side of it.
  auto run = [](float radius, float bonus) {
    PlaneEnvConfig config;
    config.success_radius = radius;
    config.success_bonus = bonus;
    PlaneEnv env(env_database(), env_index(), config);
    std::mt19937_64 rng(21);
    env.reset(rng);
    auto a = current_trajectory(env);
    StepInfo info = env.step(a.data());
    return std::make_pair(info, env.goal_local().norm());
  };
  auto [probe, d] = run(0.0f, 10.0f);
  REQUIRE_FALSE(probe.done);
  REQUIRE(d > 0.05f);

  auto [inside, d_in] = run(d + 0.01f, 10.0f);
  CHECK(d_in == d);
  CHECK(inside.success);
  CHECK(inside.done);
  CHECK_FALSE(inside.timeout);
  CHECK(inside.reward == Approx(std::exp(-d) + 10.0f).epsilon(1e-5));

  auto [bonus3, d3] = run(d + 0.01f, 3.0f);
  CHECK(bonus3.reward == Approx(std::exp(-d3) + 3.0f).epsilon(1e-5));

  auto [outside, d_out] = run(d - 0.01f, 10.0f);
  CHECK_FALSE(outside.success);
  CHECK_FALSE(outside.done);
  CHECK(outside.reward == Approx(std::exp(-d_out)).epsilon(1e-5));
}

TEST_CASE("transition term: the reward loses the jump of c at the step's transition, not the frames", "[env][plane]") {
  PlaneEnvConfig plain, with;
  plain.success_radius = with.success_radius = 0.0f;
  with.terms.transition_penalty = 0.5f;
  PlaneEnv a(env_database(), env_index(), plain), b(env_database(), env_index(), with);
  std::mt19937_64 ra(5), rb(5);
  a.reset(ra);
  b.reset(rb);
  int jumps = 0;
  for (int i = 0; i < 8; ++i) {
    auto act = current_trajectory(a);
    for (int k = 0; k < ActionLayout::kSize; ++k) act[k] += 0.8f * std::sin(1.7f * i + k);  // off the data: transitions
    const MeasuredStep mb = step_measuring_terms(b, act.data(), 0.0f);
    jumps += mb.jump > 1e-3;
    const StepInfo ia = a.step(act.data());  // the same frames: the term changes the reward only
    REQUIRE(a.matcher().frame() == b.matcher().frame());
    CHECK(mb.info.reward == Approx(ia.reward - 0.5 * mb.jump / feature::kCharacterDims).margin(1e-5));
  }
  CHECK(jumps >= 2);
  PlaneEnvConfig bad;
  bad.terms.transition_penalty = -1.0f;
  CHECK_THROWS_WITH(PlaneEnv(env_database(), env_index(), bad), Catch::Contains("transition_penalty"));
}

TEST_CASE("arrival term: success costs the square of the root speed it arrives at", "[env][plane]") {
  auto run = [](uint64_t seed, float radius, float penalty) {
    PlaneEnvConfig config;
    config.success_radius = radius;
    config.success_bonus = 10.0f;
    config.terms.arrival_speed_penalty = penalty;
    PlaneEnv env(env_database(), env_index(), config);
    std::mt19937_64 rng(seed);
    env.reset(rng);
    auto a = current_trajectory(env);
    StepInfo info = env.step(a.data());
    const float speed = env_database().root_velocities[env.matcher().frame()].norm();
    return std::make_tuple(info, env.goal_local().norm(), speed);
  };
  uint64_t seed = 21;  // the first start that moves (the database also holds standing frames)
  while (std::get<2>(run(seed, 0.0f, 2.0f)) < 0.5f) ++seed;
  auto [probe, d, v] = run(seed, 0.0f, 2.0f);
  REQUIRE_FALSE(probe.done);
  CHECK(probe.reward == Approx(std::exp(-d)).epsilon(1e-5));  // no success, no term
  auto [inside, d_in, v_in] = run(seed, d + 0.01f, 2.0f);
  REQUIRE(inside.success);
  CHECK(v_in == v);
  CHECK(inside.reward == Approx(std::exp(-d_in) + 10.0f - 2.0f * v_in * v_in).epsilon(1e-5));
  auto [plain, d_plain, v_plain] = run(seed, d + 0.01f, 0.0f);
  CHECK(plain.reward == Approx(std::exp(-d_plain) + 10.0f).epsilon(1e-5));
  PlaneEnvConfig bad;
  bad.terms.arrival_speed_penalty = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(PlaneEnv(env_database(), env_index(), bad), Catch::Contains("arrival_speed_penalty"));
}

TEST_CASE("yaw term: the reward loses the turn rate above the limit, averaged over the step's frames", "[env][plane]") {
  PlaneEnvConfig plain, with;
  plain.success_radius = with.success_radius = 0.0f;
  with.terms.yaw_rate_penalty = 2.0f;
  with.terms.yaw_rate_limit = 0.3f;
  PlaneEnv a(env_database(), env_index(), plain), b(env_database(), env_index(), with);
  std::mt19937_64 ra(9), rb(9);
  a.reset(ra);
  b.reset(rb);
  double total = 0.0;
  for (int i = 0; i < 12; ++i) {
    auto act = current_trajectory(a);
    for (int k = 0; k < ActionLayout::kSize; ++k) act[k] += 0.8f * std::sin(1.3f * i + k);  // turns
    const MeasuredStep mb = step_measuring_terms(b, act.data(), 0.3f);
    total += mb.yaw_over;
    const StepInfo ia = a.step(act.data());
    REQUIRE(a.matcher().frame() == b.matcher().frame());
    CHECK(mb.info.reward == Approx(ia.reward - 2.0 * mb.yaw_over).margin(1e-5));
  }
  CHECK(total > 0.005);  // the steps did turn faster than the limit
  PlaneEnvConfig bad;
  bad.terms.yaw_rate_limit = -0.5f;
  CHECK_THROWS_WITH(PlaneEnv(env_database(), env_index(), bad), Catch::Contains("yaw_rate_limit"));
}

TEST_CASE("timeout at t >= max_steps (200)", "[env][plane]") {
  PlaneEnv env(env_database(), env_index());
  REQUIRE(env.config().max_steps == 200);
  std::mt19937_64 rng(5);
  env.reset(rng);
  env.set_goal(Vec3(1000.0f, 0.0f, 1000.0f));  // unreachable
  StepInfo info;
  int steps = 0;
  do {
    auto a = current_trajectory(env);
    info = env.step(a.data());
    ++steps;
  } while (!info.done && steps < 1000);
  CHECK(steps == 200);
  CHECK(info.timeout);
  CHECK_FALSE(info.success);
  CHECK(env.steps() == 200);
}

TEST_CASE("a NaN action is rejected: no search, reward 0, the current frame keeps playing", "[env][plane]") {
  PlaneEnvConfig config;
  config.success_radius = 0.0f;
  PlaneEnv env(env_database(), env_index(), config);
  std::mt19937_64 rng(8);
  env.reset(rng);
  auto a = current_trajectory(env);
  a[4] = std::numeric_limits<float>::quiet_NaN();
  float query[27];
  StepInfo info;
  CHECK_FALSE(env.begin_step(a.data(), query, info));
  CHECK(info.action_invalid);

  const int transitions = env.matcher().transitions();
  const int frame = env.matcher().frame();
  info = env.step(a.data());
  CHECK(info.action_invalid);
  CHECK(info.reward == 0.0f);
  CHECK_FALSE(info.done);
  CHECK(env.matcher().transitions() == transitions);
  CHECK(env.matcher().frame() > frame);  // played on from the same clip
  CHECK(env_database().clip_of(env.matcher().frame()) == env_database().clip_of(frame));
  CHECK(env.steps() == 1);
}

TEST_CASE("bad configurations are refused with a message", "[env][plane]") {
  PlaneEnvConfig c;
  c.goal_min_distance = 3.0f;  // cannot fit in a 5 m square's half side
  CHECK_THROWS_WITH(PlaneEnv(env_database(), env_index(), c), Catch::Contains("goal_min_distance"));
  PlaneEnvConfig s;
  s.step_seconds = 0.0f;
  CHECK_THROWS_WITH(PlaneEnv(env_database(), env_index(), s), Catch::Contains("step_seconds"));
}

TEST_CASE("the env always uses matcher-free searching, fast path by default", "[env][plane]") {
  PlaneEnvConfig c;
  c.matcher.search_interval = 0.5f;
  PlaneEnv env(env_database(), env_index(), c);
  CHECK(env.matcher().config().search_interval == 0.0f);
  CHECK_FALSE(env.matcher().config().full_pose);
}
