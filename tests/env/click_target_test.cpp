#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/env/action_codec.h"
#include "shared/env/click_target.h"
#include "shared/env/plane_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

namespace {

// A plane env reset with `seed`, its character then put at the origin facing +Z (local = world).
PlaneEnv env_at_origin(const PlaneEnvConfig& config, uint64_t seed) {
  PlaneEnv env(env_database(), env_index(), config);
  std::mt19937_64 rng(seed);
  env.reset(rng);
  env.matcher().reset(env.matcher().frame(), Vec3::Zero(), 0.0f);
  return env;
}

}  // namespace

TEST_CASE("click target: a far goal is observed at the farthest training distance, along its direction",
          "[env][click]") {
  const PlaneEnvConfig config;
  PlaneEnv env = env_at_origin(config, 2);
  const ClickTargetRule rule = plane_click_rule(config);
  CHECK(rule.present_distance == Approx(2.5f * std::sqrt(2.0f)));  // the 5 m square's corner
  CHECK(rule.arrival.radius == config.success_radius);
  ClickTarget target(rule);
  std::vector<float> raw(env.observation_size()), seen(env.observation_size());

  env.set_goal(Vec3(18.0f, 0.0f, 24.0f));  // 30 m away
  env.observe(raw.data());
  target.observe(env, seen.data());
  for (int i = 0; i < 15; ++i) CHECK(seen[i] == raw[i]);  // the character's features as they are
  const float d = std::hypot(seen[15], seen[16]) / config.goal_obs_scale;
  CHECK(d == Approx(rule.present_distance).epsilon(1e-5));
  CHECK(seen[15] / seen[16] == Approx(18.0f / 24.0f).epsilon(1e-5));  // same direction
  CHECK(seen[15] > 0.0f);

  env.set_goal(Vec3(1.0f, 0.0f, 2.0f));  // a training distance: unchanged
  env.observe(raw.data());
  target.observe(env, seen.data());
  CHECK(seen == raw);

  ClickTarget off(ClickTargetRule{});  // present_distance 0: the goal as it is
  env.set_goal(Vec3(18.0f, 0.0f, 24.0f));
  env.observe(raw.data());
  off.observe(env, seen.data());
  CHECK(seen == raw);
}

TEST_CASE("click target: reaching the radius latches until the next target, a run brakes before it",
          "[env][click]") {
  const PlaneEnvConfig config;
  PlaneEnv env = env_at_origin(config, 4);
  ClickTargetRule rule = plane_click_rule(config);
  rule.brake_seconds = 0.0f;
  ClickTarget target(rule);
  env.set_goal(Vec3(0.0f, 0.0f, 3.0f));
  target.update(env);
  CHECK_FALSE(target.reached());
  CHECK_FALSE(target.stopping());
  env.set_goal(Vec3(0.0f, 0.0f, 0.4f));
  target.update(env);
  CHECK(target.reached());
  CHECK(target.stopping());
  env.set_goal(Vec3(0.0f, 0.0f, 0.8f));  // walking out of the radius (an overshoot) keeps it reached
  target.update(env);
  CHECK(target.reached());
  CHECK(target.stopping());
  target.retarget();
  CHECK_FALSE(target.reached());
  CHECK_FALSE(target.stopping());

  // Braking: a running start (faster than brake_min_speed); a stop of 1 s covers speed / 2 metres.
  for (uint64_t seed = 1;; ++seed) {
    std::mt19937_64 r(seed);
    env.reset(r);
    if (env_database().root_velocities[env.matcher().frame()].norm() > 2.3f) break;
  }
  const float speed = env_database().root_velocities[env.matcher().frame()].norm();
  const Vec3 ahead = env.matcher().root_position() + env.matcher().root_rotation() * Vec3(0.0f, 0.0f, 1.0f);
  const Vec3 forward = (ahead - env.matcher().root_position()).normalized();
  rule.brake_seconds = 1.0f;
  ClickTarget braking(rule);
  env.set_goal(env.matcher().root_position() + (0.5f * speed + 0.1f) * forward);
  braking.update(env);
  CHECK_FALSE(braking.stopping());
  env.set_goal(env.matcher().root_position() + (0.5f * speed - 0.1f) * forward);
  braking.update(env);
  CHECK(braking.stopping());
  CHECK_FALSE(braking.reached());
}

TEST_CASE("click target: the arrival query brings a walking character to rest at the target", "[env][click]") {
  PlaneEnvConfig config;
  PlaneEnv env(env_database(), env_index(), config);
  // A walking start (faster than 1 m/s), the target 0.4 m ahead: arrived at once.
  for (uint64_t seed = 1;; ++seed) {
    std::mt19937_64 rng(seed);
    env.reset(rng);
    if (env_database().root_velocities[env.matcher().frame()].norm() > 1.0f) break;
  }
  const Vec3 ahead = env.matcher().root_rotation() * Vec3(0.0f, 0.0f, 0.4f);
  env.set_goal(env.matcher().root_position() + ahead);
  ClickTarget target(plane_click_rule(config));
  target.update(env);
  REQUIRE(target.reached());
  float action[ActionLayout::kSize];
  for (int step = 0; step < 20; ++step) {  // 4 s
    target.arrival_query(env, action);
    env.step(action);
  }
  const float speed = env_database().root_velocities[env.matcher().frame()].norm();
  INFO("distance " << env.goal_local().norm() << " m, speed " << speed << " m/s");
  CHECK(env.goal_local().norm() < 1.0f);
  CHECK(speed < 0.2f);
}

TEST_CASE("click target: come to rest inside the radius, the arrival query holds it where it stands", "[env][click]") {
  PlaneEnvConfig config;
  PlaneEnv env(env_database(), env_index(), config);
  auto speed = [&] { return env_database().root_velocities[env.matcher().frame()].norm(); };
  auto query_reach = [&](const ClickTarget& t) {  // m: how far the query's first future point lies
    float action[ActionLayout::kSize], raw[ActionLayout::kSize];
    t.arrival_query(env, action);
    decode_action(env_database(), action, raw);
    return std::hypot(raw[0], raw[1]);
  };
  const ClickTargetRule rule = plane_click_rule(config);
  // Walking (faster than rest_speed), the target 0.4 m to its side: reached, not standing.
  for (uint64_t seed = 1;; ++seed) {
    std::mt19937_64 rng(seed);
    env.reset(rng);
    if (speed() > 1.0f) break;
  }
  const Vec3 side = env.matcher().root_rotation() * Vec3(0.4f, 0.0f, 0.0f);
  env.set_goal(env.matcher().root_position() + side);
  ClickTarget walking(rule);
  walking.update(env);
  REQUIRE(walking.reached());
  CHECK_FALSE(walking.standing());
  CHECK(query_reach(walking) > 0.3f);  // homing on the target
  // At rest, the target 0.4 m to its side: it stands where it is; a new target lets it go.
  for (uint64_t seed = 1;; ++seed) {
    std::mt19937_64 rng(seed);
    env.reset(rng);
    if (speed() < 0.05f) break;
  }
  env.set_goal(env.matcher().root_position() + env.matcher().root_rotation() * Vec3(0.4f, 0.0f, 0.0f));
  ClickTarget resting(rule);
  resting.update(env);
  REQUIRE(resting.reached());
  CHECK(resting.standing());
  CHECK(query_reach(resting) < 0.01f);  // its own spot, not the target 0.4 m away
  resting.retarget();
  CHECK_FALSE(resting.standing());
}
