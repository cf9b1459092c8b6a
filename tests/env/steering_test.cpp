#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "env_fixture.h"
#include "shared/env/action_codec.h"
#include "shared/env/plane_env.h"
#include "shared/env/steering.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

namespace {
// Raw trajectory (root frame) the steering controller asks for.
void steer(const PlaneEnv& env, const Vec2& v, const Vec2& f, float* raw) {
  float a[12];
  steering_action(env.matcher(), v, f, BaselineConfig{}, a);
  decode_action(env_database(), a, raw);
}
}  // namespace

TEST_CASE("steering: the trajectory goes where the stick points and faces where asked", "[env][steering]") {
  PlaneEnv env(env_database(), env_index());
  std::mt19937_64 rng(4);
  env.reset(rng);
  env.matcher().reset(env.matcher().frame(), Vec3::Zero(), 0.7f);  // facing world (sin .7, cos .7)
  const Quat q = env.matcher().root_rotation();
  float raw[12];
  // The stick pushed towards the character's left, in world terms.
  const Vec3 left = q * Vec3::UnitX();
  steer(env, Vec2(left.x(), left.z()) * 1.5f, Vec2(left.x(), left.z()), raw);
  CHECK(raw[4] > 0.5f);                   // +60 frames: well to the left (root frame +X)
  CHECK(raw[4] > raw[2]);
  CHECK(raw[4] > raw[0]);
  CHECK(raw[10] > 0.5f);                  // and turning to face left
  for (int i = 0; i < 3; ++i) CHECK(std::hypot(raw[6 + 2 * i], raw[7 + 2 * i]) == Approx(1.0f).margin(1e-3));
  // Straight ahead, facing kept (zero facing).
  const Vec3 fwd = q * Vec3::UnitZ();
  steer(env, Vec2(fwd.x(), fwd.z()) * 1.5f, Vec2::Zero(), raw);
  CHECK(raw[5] > 0.8f);
  CHECK(std::abs(raw[4]) < 0.4f);
  CHECK(raw[11] > 0.9f);
}

TEST_CASE("steering: a released stick stops the trajectory, the same desire as the baseline's gives its action", "[env][steering]") {
  PlaneEnv env(env_database(), env_index());
  std::mt19937_64 rng(5);
  env.reset(rng);
  float raw[12];
  steer(env, Vec2::Zero(), Vec2::Zero(), raw);
  const Vec3 v = env_database().root_velocities[env.matcher().frame()];
  // Only the momentum of the frame playing carries it on.
  CHECK(std::hypot(raw[4], raw[5]) < std::hypot(v.x(), v.z()) * 0.6f + 0.05f);
  // A far goal straight ahead: the baseline's desire is max_speed towards it; the stick's the same.
  const Vec3 goal = env.matcher().to_world(Vec3(0.0f, 0.0f, 50.0f));
  float a[12], b[12];
  baseline_action(env.matcher(), goal, BaselineConfig{}, a);
  const Vec3 d = (goal - env.matcher().root_position()).normalized() * BaselineConfig{}.max_speed;
  steering_action(env.matcher(), Vec2(d.x(), d.z()), Vec2(d.x(), d.z()), BaselineConfig{}, b);
  for (int i = 0; i < 12; ++i) CHECK(b[i] == Approx(a[i]).margin(0.05));
}

TEST_CASE("steering: NaN input is refused", "[env][steering]") {
  PlaneEnv env(env_database(), env_index());
  std::mt19937_64 rng(6);
  env.reset(rng);
  float a[12];
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_AS(steering_action(env.matcher(), Vec2(nan, 0), Vec2::Zero(), BaselineConfig{}, a), std::invalid_argument);
  CHECK_THROWS_AS(steering_action(env.matcher(), Vec2(0, 0), Vec2(0, nan), BaselineConfig{}, a), std::invalid_argument);
}
