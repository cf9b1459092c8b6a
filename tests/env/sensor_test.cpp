#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "env_fixture.h"
#include "shared/env/obstacle_env.h"
#include "shared/env/sensor.h"

using namespace mmrl;
using mmrl::test::disc;

namespace {

SensorConfig centred() {
  SensorConfig s;  // 9 x 9 cells of 0.5 m, centred on the character, occupancy now only
  s.forward_offset = 0.0f;
  s.lookahead.clear();
  return s;
}

std::vector<float> sense(const SensorConfig& s, const std::vector<Obstacle>& obs, const Vec2& root, float yaw) {
  ObstacleHash hash;
  hash.build(obs, 16.0f, 1.2f);
  // yaw about +Y, 0 = +Z: local +Z (forward) and +X (left) in world (x, z).
  const Vec2 forward(std::sin(yaw), std::cos(yaw)), left(std::cos(yaw), -std::sin(yaw));
  std::vector<float> out(s.size(), -1.0f);
  std::vector<int> scratch;
  sense_occupancy(s, hash, root, forward, left, out.data(), scratch);
  return out;
}


}  // namespace

TEST_CASE("sensor: cell layout on a known scene", "[env][sensor]") {
  const SensorConfig s = centred();
  CHECK(sensor_cell_center(s, 4, 4).isApprox(Vec2(0.0f, 0.0f)));
  CHECK(sensor_cell_center(s, 8, 0).isApprox(Vec2(-2.0f, 2.0f)));
  // A disc 1.5 m ahead covers cell (row 7, col 4) whole; one 1.5 m to the left covers (4, 7).
  const auto out = sense(s, {disc(Vec2(0.0f, 1.5f), 0.6f), disc(Vec2(1.5f, 0.0f), 0.6f)}, Vec2::Zero(), 0.0f);
  CHECK(out[7 * 9 + 4] == 1.0f);
  CHECK(out[4 * 9 + 7] == 1.0f);
  CHECK(out[1 * 9 + 4] == 0.0f);  // behind
  CHECK(out[4 * 9 + 1] == 0.0f);  // right
  float total = 0.0f;
  for (float v : out) {
    CHECK(v >= 0.0f);
    CHECK(v <= 1.0f);
    total += v;
  }
  // Each disc covers about pi 0.6^2 / 0.25 = 4.5 cells' worth.
  CHECK(total == Approx(2.0f * 3.14159f * 0.36f / 0.25f).epsilon(0.25));

  // A small disc on a cell corner covers a fraction of each of the four cells around it.
  const auto corner = sense(s, {disc(Vec2(0.25f, 1.25f), 0.3f)}, Vec2::Zero(), 0.0f);
  for (int idx : {6 * 9 + 4, 6 * 9 + 5, 7 * 9 + 4, 7 * 9 + 5}) {
    CHECK(corner[idx] > 0.0f);
    CHECK(corner[idx] < 1.0f);
  }
  // Nothing in range: all zero; the forward offset shifts the grid ahead.
  const auto empty = sense(s, {disc(Vec2(6.0f, 6.0f), 0.5f)}, Vec2::Zero(), 0.0f);
  for (float v : empty) CHECK(v == 0.0f);
  SensorConfig ahead = s;
  ahead.forward_offset = 1.0f;
  const auto shifted = sense(ahead, {disc(Vec2(0.0f, 1.5f), 0.6f)}, Vec2::Zero(), 0.0f);
  CHECK(shifted[5 * 9 + 4] == 1.0f);
}

TEST_CASE("sensor rotates with the root: an obstacle ahead is in the front cells at any heading", "[env][sensor]") {
  const SensorConfig s = centred();
  const Vec2 root(1.0f, -2.0f);
  std::vector<float> reference;
  for (float yaw : {0.0f, 0.7f, 1.6f, 3.0f, -2.2f, -0.4f}) {
    const Vec2 forward(std::sin(yaw), std::cos(yaw)), left(std::cos(yaw), -std::sin(yaw));
    // 1.5 m ahead and 1 m to the left of the character, whatever its heading.
    const auto out = sense(s, {disc(root + forward * 1.5f + left * 1.0f, 0.6f)}, root, yaw);
    CHECK(out[7 * 9 + 6] == 1.0f);
    CHECK(out[1 * 9 + 2] == 0.0f);
    if (reference.empty()) {
      reference = out;
      continue;
    }
    float diff = 0.0f;
    for (size_t i = 0; i < out.size(); ++i) diff += std::abs(out[i] - reference[i]);
    CHECK(diff < 0.25f);  // the same picture up to subsamples on a disc's edge
  }
}

TEST_CASE("sensor through the env: the observation's sensor slice follows the matcher's heading", "[env][sensor]") {
  ObstacleEnvConfig c;
  c.sensor = centred();
  ObstacleEnv env(test::env_database(), test::env_index(), c);
  const auto& layout = env.observation_layout();
  REQUIRE(layout.slices.size() == 3);
  REQUIRE(layout.slices[2].name == "sensor");
  REQUIRE(layout.slices[2].begin == 17);
  REQUIRE(env.observation_size() == 17 + 81);  // occupancy now only (centred() has no lookahead)
  std::mt19937_64 rng(2);
  env.reset(rng);
  const int frame = env.matcher().frame();
  for (float yaw : {0.0f, 2.0f, -1.0f}) {
    env.matcher().reset(frame, Vec3(0.5f, 0.0f, 0.5f), yaw);
    const Vec3 ahead = env.matcher().to_world(Vec3(0.0f, 0.0f, 2.0f));
    env.set_scene({disc(Vec2(ahead.x(), ahead.z()), 0.6f)}, Vec3(3.0f, 0.0f, 3.0f));
    std::vector<float> obs(env.observation_size());
    env.observe(obs.data());
    CHECK(obs[17 + 8 * 9 + 4] == 1.0f);  // row 8 = 2 m ahead
    CHECK(obs[17 + 0 * 9 + 4] == 0.0f);  // 2 m behind
  }
}

TEST_CASE("sensor lookahead planes: occupancy of the obstacles moved on, in the root frame now", "[env][sensor]") {
  ObstacleEnvConfig c;
  c.sensor = centred();
  c.sensor.lookahead = {0.5f, 1.0f};
  ObstacleEnv env(test::env_database(), test::env_index(), c);
  REQUIRE(env.observation_size() == 17 + 3 * 81);
  const std::string json = env.observation_layout().to_json();
  CHECK(json.find("sensor_lookahead_0") != std::string::npos);
  CHECK(json.find("sensor_lookahead_1") != std::string::npos);
  std::mt19937_64 rng(2);
  env.reset(rng);
  env.matcher().reset(env.matcher().frame(), Vec3::Zero(), 0.0f);  // at the origin facing +Z: left = +x
  // 2 m ahead and 2 m to the left, drifting right at 2 m/s: in front of the character after 1 s.
  Obstacle o = disc(Vec2(2.0f, 2.0f), 0.4f);
  o.velocity = Vec2(-2.0f, 0.0f);
  env.set_scene({o}, Vec3(5.0f, 0.0f, 5.0f));
  std::vector<float> obs(env.observation_size());
  env.observe(obs.data());
  const float* now = obs.data() + 17;
  const float* half = now + 81;
  const float* one = now + 162;
  CHECK(now[8 * 9 + 8] == 1.0f);   // row 8 = 2 m ahead, col 8 = 2 m left
  CHECK(now[8 * 9 + 4] == 0.0f);
  CHECK(half[8 * 9 + 6] == 1.0f);  // 1 m left after 0.5 s
  CHECK(half[8 * 9 + 8] == 0.0f);
  CHECK(one[8 * 9 + 4] == 1.0f);   // straight ahead after 1 s
  CHECK(one[8 * 9 + 8] == 0.0f);
  // The default: 0.5, 1 and 1.5 s planes after the occupancy now; without lookahead the 81-value layout.
  CHECK(ObstacleEnv(test::env_database(), test::env_index()).observation_size() == 17 + 4 * 81);
  ObstacleEnvConfig plain;
  plain.sensor.lookahead.clear();
  ObstacleEnv now_only(test::env_database(), test::env_index(), plain);
  CHECK(now_only.observation_size() == 17 + 81);
  CHECK(now_only.observation_layout().to_json().find("lookahead") == std::string::npos);
}

TEST_CASE("sensor config errors are reported", "[env][sensor]") {
  SensorConfig s;
  s.cells = 0;
  CHECK_THROWS_AS(validate(s), std::invalid_argument);
  s = SensorConfig{};
  s.cell_size = -1.0f;
  CHECK_THROWS_AS(validate(s), std::invalid_argument);
  s = SensorConfig{};
  s.subsamples = 0;
  CHECK_THROWS_AS(validate(s), std::invalid_argument);
  s = SensorConfig{};
  s.lookahead = {0.5f, -1.0f};
  CHECK_THROWS_AS(validate(s), std::invalid_argument);
  s.lookahead = {std::nanf("")};
  CHECK_THROWS_AS(validate(s), std::invalid_argument);
}
