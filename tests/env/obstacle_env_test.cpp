#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/db/features.h"
#include "shared/env/action_codec.h"
#include "shared/env/obstacle_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;
using mmrl::test::MeasuredStep;
using mmrl::test::step_measuring_terms;
using mmrl::test::disc;
using mmrl::test::walking_start;

namespace {

std::vector<float> current_trajectory(const ObstacleEnv& env) {
  const float* f = env.matcher().current_feature();
  return std::vector<float>(f + feature::kTrajectoryBegin, f + feature::kDims);
}



}  // namespace

TEST_CASE("obstacle reset: level sets goal area and obstacle speed, start and goal are clear", "[env][obstacles]") {
  ObstacleEnvConfig c;
  for (int level : {0, 4, 10}) {
    c.level = level;
    ObstacleEnv env(env_database(), env_index(), c);
    const CurriculumLevel lv = curriculum_level(level);
    for (uint64_t seed = 0; seed < 20; ++seed) {
      std::mt19937_64 rng(seed);
      env.reset(rng);
      CHECK(env.obstacles().size() == 100u);
      CHECK(std::abs(env.goal().x()) <= 0.5f * lv.goal_area);
      CHECK(std::abs(env.goal().z()) <= 0.5f * lv.goal_area);
      CHECK_FALSE(env.colliding());
      const Vec2 g(env.goal().x(), env.goal().z());
      for (const Obstacle& o : env.obstacles()) {
        CHECK(o.position.norm() >= o.radius + c.field.start_clearance);
        CHECK((o.position - g).norm() >= o.radius + c.field.goal_clearance);
        CHECK(o.velocity.norm() <= lv.speed_factor * c.field.max_speed + 1e-5f);
      }
    }
  }
  CHECK_THROWS_AS(ObstacleEnv(env_database(), env_index(), [] { ObstacleEnvConfig b; b.level = 11; return b; }()),
                  std::invalid_argument);
}

TEST_CASE("obstacle step: an obstacle on the spot ends the episode with a collision", "[env][obstacles]") {
  ObstacleEnv env(env_database(), env_index());
  walking_start(env, 1);
  const Vec3 p = env.matcher().root_position();
  env.set_scene({disc(Vec2(p.x(), p.z()), 0.5f)}, Vec3(4.0f, 0.0f, 4.0f));
  CHECK(env.colliding());
  const auto a = current_trajectory(env);
  const StepInfo info = env.step(a.data());
  CHECK(info.collision);
  CHECK(info.done);
  CHECK_FALSE(info.success);
}

TEST_CASE("obstacle step: collisions are checked at every played frame, not only at the step's end",
          "[env][obstacles]") {
  ObstacleEnv env(env_database(), env_index());
  walking_start(env, 3);
  const auto a = current_trajectory(env);
  // Where the root will be after the step, found on a copy without obstacles.
  ObstacleEnv probe = env;
  probe.set_scene({}, env.goal());
  probe.step(a.data());
  const Vec3 mid = 0.5f * (env.matcher().root_position() + probe.matcher().root_position());
  // A fast disc crossing the path: 1.2 m to one side at the start, 1.2 m to the other at the end.
  const Vec3 side = env.matcher().root_rotation() * Vec3(1.0f, 0.0f, 0.0f);
  const Vec2 s(side.x(), side.z()), m(mid.x(), mid.z());
  const Vec2 velocity = -s * (2.4f / env.step_seconds());
  env.set_scene({disc(m + 1.2f * s, 0.25f, velocity)}, env.goal());
  const StepInfo info = env.step(a.data());
  CHECK(info.collision);
  CHECK(info.done);
  // Neither the start nor the end of the step overlapped: only the frame checks catch it.
  const Vec3 end = probe.matcher().root_position();
  CHECK((Vec2(end.x(), end.z()) - (m - 1.2f * s)).norm() > 0.25f + env.config().character_radius);
}

TEST_CASE("hits count the action's trajectory points inside obstacles", "[env][obstacles]") {
  ObstacleEnv env(env_database(), env_index());
  walking_start(env, 5);
  const auto a = current_trajectory(env);
  float world[12];
  action_to_world(env.matcher(), a.data(), world);
  std::vector<Obstacle> on_points;
  for (int i = 0; i < 3; ++i) on_points.push_back(disc(Vec2(world[2 * i], world[2 * i + 1]), 0.1f));
  env.set_scene(on_points, Vec3(6.0f, 0.0f, 6.0f));
  CHECK(env.count_hits(a.data()) == 3);
  env.set_scene({on_points[0], on_points[2]}, env.goal());
  CHECK(env.count_hits(a.data()) == 2);
  env.set_scene({disc(Vec2(world[4], world[5]) + Vec2(0.3f, 0.0f), 0.1f)}, env.goal());
  CHECK(env.count_hits(a.data()) == 0);  // near, not inside
}

TEST_CASE("hit reward: exp(-|g|) + exp(-hits), without it exp(-|g|)", "[env][obstacles]") {
  ObstacleEnvConfig with, without;
  without.hit_reward = false;
  ObstacleEnv a(env_database(), env_index(), with), b(env_database(), env_index(), without);
  walking_start(a, 7);
  walking_start(b, 7);
  const auto act = current_trajectory(a);
  float world[12];
  action_to_world(a.matcher(), act.data(), world);
  // Two trajectory points covered by small still discs far enough off the walked path? The
  // character walks along them, so put the discs on the +40 and +60 points and play one step
  // (0.2 s: the root stays well short of the +40 frame point, 0.33 s ahead).
  std::vector<Obstacle> scene = {disc(Vec2(world[2], world[3]), 0.08f), disc(Vec2(world[4], world[5]), 0.08f)};
  for (ObstacleEnv* e : {&a, &b}) e->set_scene(scene, Vec3(8.0f, 0.0f, -8.0f));
  const StepInfo ia = a.step(act.data()), ib = b.step(act.data());
  REQUIRE_FALSE(ia.done);
  REQUIRE_FALSE(ib.done);
  CHECK(ia.hits == 2);
  CHECK(ib.hits == 2);  // counted either way, rewarded only with the switch on
  const float d = a.goal_local().norm();
  CHECK(b.goal_local().norm() == Approx(d));
  CHECK(ia.reward == Approx(std::exp(-d) + std::exp(-2.0f)));
  CHECK(ib.reward == Approx(std::exp(-d)));
  // A clear trajectory earns the full hit term.
  a.set_scene({}, a.goal());
  const auto act2 = current_trajectory(a);
  const StepInfo clear = a.step(act2.data());
  CHECK(clear.hits == 0);
  CHECK(clear.reward == Approx(std::exp(-a.goal_local().norm()) + 1.0f));
}

TEST_CASE("motion terms: the obstacle task takes the transition and yaw terms off its reward too", "[env][obstacles]") {
  ObstacleEnvConfig plain, with;
  with.terms.transition_penalty = 0.5f;
  with.terms.yaw_rate_penalty = 2.0f;
  with.terms.yaw_rate_limit = 0.3f;
  ObstacleEnv a(env_database(), env_index(), plain), b(env_database(), env_index(), with);
  walking_start(a, 7);
  walking_start(b, 7);
  for (ObstacleEnv* e : {&a, &b}) e->set_scene({}, Vec3(30.0f, 0.0f, 30.0f));  // no disc, a far goal
  double total = 0.0;
  for (int i = 0; i < 10; ++i) {
    auto act = current_trajectory(a);
    for (int k = 0; k < ActionLayout::kSize; ++k) act[k] += 0.8f * std::sin(1.3f * i + k);  // off the data: turns
    const MeasuredStep mb = step_measuring_terms(b, act.data(), 0.3f);
    const double expected = 0.5 * mb.jump / feature::kCharacterDims + 2.0 * mb.yaw_over;
    total += expected;
    const StepInfo ia = a.step(act.data());
    REQUIRE_FALSE(ia.done);
    REQUIRE(a.matcher().frame() == b.matcher().frame());
    CHECK(mb.info.reward == Approx(ia.reward - expected).margin(1e-5));
  }
  CHECK(total > 0.01);
  ObstacleEnvConfig bad;
  bad.terms.transition_penalty = -1.0f;
  CHECK_THROWS_WITH(ObstacleEnv(env_database(), env_index(), bad), Catch::Contains("transition_penalty"));
}

TEST_CASE("obstacle episode ends on success or after max_steps", "[env][obstacles]") {
  ObstacleEnvConfig c;
  c.max_steps = 3;
  ObstacleEnv env(env_database(), env_index(), c);
  walking_start(env, 11);
  env.set_scene({}, env.matcher().to_world(Vec3(0.0f, 0.0f, 30.0f)));
  StepInfo info;
  for (int k = 0; k < 3; ++k) {
    const auto a = current_trajectory(env);
    info = env.step(a.data());
  }
  CHECK(info.timeout);
  CHECK(info.done);
  CHECK_FALSE(info.success);

  walking_start(env, 11);
  const auto a = current_trajectory(env);
  ObstacleEnv probe = env;  // where the step will end: put the goal there
  probe.set_scene({}, env.goal());
  probe.step(a.data());
  env.set_scene({}, probe.matcher().root_position());
  info = env.step(a.data());
  const float d = env.goal_local().norm();
  CHECK(d < 1e-3f);
  CHECK(info.success);
  CHECK(info.done);
  CHECK(info.reward == Approx(std::exp(-d) + 1.0f + c.success_bonus));
  float nan_action[12];
  for (float& v : nan_action) v = std::nanf("");
  walking_start(env, 13);
  info = env.step(nan_action);
  CHECK(info.action_invalid);
  CHECK(info.reward == 0.0f);
}
