#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/env/clearance_sensor.h"
#include "shared/env/obstacle_env.h"

using namespace mmrl;
using mmrl::test::disc;

TEST_CASE("first contact time: closing, passing, touching, receding", "[env][obstacles][clearance]") {
  // A disc 3 m ahead closing at 1 m/s, reach 0.5 m: contact after 2.5 s.
  CHECK(first_contact_time(Vec2(0, 3), Vec2(0, -1), 0.5f, 10.0f) == Approx(2.5f));
  CHECK(first_contact_time(Vec2(0, 3), Vec2(0, -1), 0.5f, 2.0f) == Approx(2.0f));   // beyond the horizon
  CHECK(first_contact_time(Vec2(2, 3), Vec2(0, -1), 0.5f, 10.0f) == Approx(10.0f)); // passes 2 m to the side
  CHECK(first_contact_time(Vec2(0, 0.3f), Vec2(0, 1), 0.5f, 10.0f) == 0.0f);        // touching now
  CHECK(first_contact_time(Vec2(0, 3), Vec2(0, 1), 0.5f, 10.0f) == Approx(10.0f));  // moving away
  CHECK(first_contact_time(Vec2(0, 3), Vec2(0, 0), 0.5f, 10.0f) == Approx(10.0f));  // both still
  // Grazing at an angle: offset (0.4, 3), moving straight down, reach 0.5 -> contact when dz = sqrt(0.25 - 0.16).
  CHECK(first_contact_time(Vec2(0.4f, 3), Vec2(0, -2), 0.5f, 10.0f) == Approx((3.0f - 0.3f) / 2.0f));
}

TEST_CASE("clearance rays in the root frame: a disc ahead, a disc coming from the left, standing still",
          "[env][obstacles][clearance]") {
  ClearanceConfig c;
  c.rays = 8;
  c.speeds = {1.0f, 2.0f};
  c.horizon = 2.0f;
  REQUIRE(c.size() == 17);
  // The character at (5, 5) facing world -X (so its left, +X local, is world -Z).
  const Vec2 root(5, 5), forward(-1, 0), left(0, -1);
  // A still disc 2.3 m ahead (edge at 2.0 m minus the character's 0.3 m): walking at 1 m/s touches at
  // t = (2.3 - 0.5 - 0.3) / 1 = 1.5 s, at 2 m/s at 0.75 s; standing still never.
  std::vector<Obstacle> discs = {disc(root + 2.3f * forward, 0.5f)};
  std::vector<float> out(17, -1.0f);
  sense_clearance(c, discs, root, forward, left, 0.3f, out.data());
  CHECK(out[0] == Approx(1.0f - 1.5f / 2.0f));      // speed 1, heading 0 (forward)
  CHECK(out[8 + 0] == Approx(1.0f - 0.75f / 2.0f)); // speed 2, heading 0
  CHECK(out[4] == Approx(0.0f));                    // walking backwards: free
  CHECK(out[16] == Approx(0.0f));                   // standing still: free
  // A disc 3 m to the left moving towards the character at 1 m/s: standing still it arrives after
  // (3 - 0.8) / 1 = 2.2 s > horizon (free); walking left at 1 m/s, after 1.1 s.
  discs = {disc(root + 3.0f * left, 0.5f, -1.0f * left)};
  sense_clearance(c, discs, root, forward, left, 0.3f, out.data());
  CHECK(out[2] == Approx(1.0f - 1.1f / 2.0f));  // heading 2 of 8 = 90 degrees: left
  CHECK(out[16] == Approx(0.0f));
  CHECK(out[6] == Approx(0.0f));                // walking right at 1 m/s: the disc never catches up
  discs[0].velocity = -2.0f * left;             // at 2 m/s it catches the still character at 1.1 s
  sense_clearance(c, discs, root, forward, left, 0.3f, out.data());
  CHECK(out[16] == Approx(1.0f - 1.1f / 2.0f));
  for (float v : out) {
    CHECK(v >= 0.0f);
    CHECK(v <= 1.0f);
  }
}

TEST_CASE("the obstacle env observes clearance rays after the sensor when asked, and only then",
          "[env][obstacles][clearance]") {
  ObstacleEnvConfig plain;
  ObstacleEnvConfig rays;
  rays.clearance.rays = 16;
  ObstacleEnv a(test::env_database(), test::env_index(), plain);
  ObstacleEnv b(test::env_database(), test::env_index(), rays);
  REQUIRE(b.observation_size() == a.observation_size() + 33);
  const ObservationLayout::Slice* s = b.observation_layout().find("clearance");
  REQUIRE(s != nullptr);
  CHECK(s->begin == a.observation_size());
  CHECK(a.observation_layout().find("clearance") == nullptr);
  CHECK(a.observation_layout().to_json().find("clearance") == std::string::npos);  // shipped layouts unchanged
  std::mt19937_64 ra(3), rb(3);
  a.reset(ra);
  b.reset(rb);
  std::vector<float> oa(static_cast<size_t>(a.observation_size())), ob(static_cast<size_t>(b.observation_size()));
  a.observe(oa.data());
  b.observe(ob.data());
  for (int i = 0; i < a.observation_size(); ++i) CHECK(oa[static_cast<size_t>(i)] == ob[static_cast<size_t>(i)]);
  // The slice is what sense_clearance gives for the env's discs and root frame.
  std::vector<float> expect(33);
  const ObstacleEnv::SensorFrame f = b.sensor_frame();
  sense_clearance(rays.clearance, b.obstacles(), f.root, f.forward, f.left, rays.character_radius, expect.data());
  for (int k = 0; k < 33; ++k) CHECK(ob[static_cast<size_t>(s->begin + k)] == expect[static_cast<size_t>(k)]);
  ObstacleEnvConfig bad;
  bad.clearance.rays = 4;
  bad.clearance.speeds = {};
  CHECK_THROWS_WITH(ObstacleEnv(test::env_database(), test::env_index(), bad), Catch::Contains("speed"));
}
