#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "shared/env/obstacle_hash.h"

using namespace mmrl;

namespace {

// 3000 random points around `centre` (also outside the arena): the hash's point and disc queries agree
// with brute force. Returns how many points lay inside a disc.
int check_hash_against_brute_force(const std::vector<Obstacle>& obs, const ObstacleHash& hash, const Vec2& centre,
                                   std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(-9.0f, 9.0f);
  std::vector<int> found;
  int inside = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 p = centre + Vec2(u(rng), u(rng));
    const bool brute = disc_overlaps_any(obs, p, 0.0f);
    CHECK(hash.point_inside(p) == brute);
    inside += brute;
    hash.query_disc(p, 0.7f, found);
    int expected = 0;
    for (const Obstacle& o : obs) expected += (o.position - p).norm() < o.radius + 0.7f;
    CHECK(static_cast<int>(found.size()) == expected);
    CHECK((found.empty() != disc_overlaps_any(obs, p, 0.7f)));
  }
  return inside;
}

}  // namespace

TEST_CASE("obstacles drift with constant velocity and bounce off the walls", "[env][obstacles]") {
  std::vector<Obstacle> obs(1);
  obs[0].position = Vec2(6.0f, 0.0f);
  obs[0].velocity = Vec2(1.0f, 0.5f);
  obs[0].radius = 0.5f;
  const float arena = 14.0f;  // wall at 7: the disc touches it when its centre reaches 6.5
  move_obstacles(obs, arena, 0.25f);
  CHECK(obs[0].position.x() == Approx(6.25f));
  CHECK(obs[0].position.y() == Approx(0.125f));
  move_obstacles(obs, arena, 0.5f);  // would reach 6.75: mirrored back to 6.25
  CHECK(obs[0].position.x() == Approx(6.25f));
  CHECK(obs[0].velocity.x() == Approx(-1.0f));
  CHECK(obs[0].velocity.y() == Approx(0.5f));  // the other component is untouched
}

TEST_CASE("a random field stays inside the arena", "[env][obstacles]") {
  ObstacleFieldConfig c;
  c.max_speed = 3.0f;
  std::mt19937_64 rng(5);
  auto obs = spawn_obstacles(c, 1.0f, Vec2::Zero(), Vec2(3.0f, 2.0f), rng);
  REQUIRE(obs.size() == static_cast<size_t>(c.count));
  const std::vector<Obstacle> start = obs;
  for (int k = 0; k < 2000; ++k) move_obstacles(obs, c.arena, 1.0f / 60.0f);
  int moved = 0;
  for (size_t i = 0; i < obs.size(); ++i) {
    const float lim = 0.5f * c.arena - obs[i].radius + 1e-4f;
    CHECK(std::abs(obs[i].position.x()) <= lim);
    CHECK(std::abs(obs[i].position.y()) <= lim);
    CHECK(obs[i].velocity.norm() == Approx(start[i].velocity.norm()).margin(1e-5));  // speed kept
    moved += (obs[i].position - start[i].position).norm() > 0.1f;
  }
  CHECK(moved > 90);
}

TEST_CASE("spawn: radius range, speed x factor, clear of start and goal", "[env][obstacles]") {
  ObstacleFieldConfig c;
  const Vec2 start(0.0f, 0.0f), goal(-4.0f, 3.5f);
  for (uint64_t seed = 0; seed < 30; ++seed) {
    std::mt19937_64 rng(seed);
    const float factor = 0.1f * (seed % 11);
    for (const Obstacle& o : spawn_obstacles(c, factor, start, goal, rng)) {
      CHECK(o.radius >= c.radius_min);
      CHECK(o.radius <= c.radius_max);
      CHECK((o.position - start).norm() >= o.radius + c.start_clearance);
      CHECK((o.position - goal).norm() >= o.radius + c.goal_clearance);
      CHECK(o.velocity.norm() <= factor * c.max_speed + 1e-5f);
    }
  }
  std::mt19937_64 rng(1);
  for (const Obstacle& o : spawn_obstacles(c, 0.0f, start, goal, rng)) CHECK(o.velocity.norm() == 0.0f);
  c.start_clearance = 30.0f;  // covers the whole arena
  CHECK_THROWS_AS(spawn_obstacles(c, 1.0f, start, goal, rng), std::runtime_error);
  c = ObstacleFieldConfig{};
  c.radius_min = 0.0f;
  CHECK_THROWS_AS(spawn_obstacles(c, 1.0f, start, goal, rng), std::invalid_argument);
}

TEST_CASE("hash queries agree with brute force", "[env][obstacles]") {
  ObstacleFieldConfig c;
  std::mt19937_64 rng(9);
  const auto obs = spawn_obstacles(c, 1.0f, Vec2::Zero(), Vec2(2.0f, 2.0f), rng);
  ObstacleHash hash;
  hash.build(obs, c.arena, 1.2f);
  CHECK(check_hash_against_brute_force(obs, hash, Vec2::Zero(), rng) > 100);  // occupied points too, not only free ones
}

TEST_CASE("an arena off the origin: spawn around its centre, bounce off its walls, hash agrees with brute force",
          "[env][obstacles]") {
  ObstacleFieldConfig c;
  c.max_speed = 3.0f;
  const Vec2 centre(5.5f, -3.25f), goal = centre + Vec2(2.0f, 1.0f);
  std::mt19937_64 rng(12);
  auto obs = spawn_obstacles(c, 1.0f, centre, goal, rng);
  REQUIRE(obs.size() == static_cast<size_t>(c.count));
  const float half = 0.5f * c.arena;
  for (const Obstacle& o : obs) {
    CHECK(std::abs(o.position.x() - centre.x()) <= half - o.radius);
    CHECK(std::abs(o.position.y() - centre.y()) <= half - o.radius);
    CHECK((o.position - centre).norm() >= o.radius + c.start_clearance);
  }
  for (int k = 0; k < 2000; ++k) move_obstacles(obs, c.arena, 1.0f / 60.0f, centre);
  bool beyond_origin_walls = false;  // a disc where an origin-centred arena would not let it be
  for (const Obstacle& o : obs) {
    CHECK(std::abs(o.position.x() - centre.x()) <= half - o.radius + 1e-4f);
    CHECK(std::abs(o.position.y() - centre.y()) <= half - o.radius + 1e-4f);
    beyond_origin_walls |= std::abs(o.position.x()) > half - o.radius || std::abs(o.position.y()) > half - o.radius;
  }
  CHECK(beyond_origin_walls);
  ObstacleHash hash;
  hash.build(obs, c.arena, 1.2f, centre);
  CHECK(check_hash_against_brute_force(obs, hash, centre, rng) > 100);
}
