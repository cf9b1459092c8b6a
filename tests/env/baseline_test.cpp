#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <memory>
#include <random>

#include "env_fixture.h"
#include "shared/env/action_codec.h"
#include "shared/env/baseline.h"
#include "shared/env/plane_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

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
