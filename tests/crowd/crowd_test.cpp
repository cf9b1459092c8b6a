#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "shared/crowd/crowd.h"
#include "shared/db/database_sources.h"
#include "shared/db/features.h"
#include "shared/env/obstacle_env.h"

using namespace mmrl;

namespace {
const Database& db() {
  static const Database d = build_default_database(5, 2.0f, true);
  return d;
}
const SearchIndex& index() {
  static const SearchIndex i(db());
  return i;
}
// Plays `frames` frames, the baseline acting for every member whose step is over.
void play_baseline(Crowd& c, int frames) {
  std::vector<float> a;
  for (int f = 0; f < frames; ++f) {
    a.resize(c.idle().size() * 12);
    c.baseline_idle(a.data());
    c.act_idle(a.data());
    c.play_frame();
  }
}
int sensor_sum_ahead(const std::vector<float>& obs) {
  // Plane 0 (now), the cells ahead of the character: rows above the middle.
  const SensorConfig s;
  int on = 0;
  for (int row = s.cells / 2 + 1; row < s.cells; ++row)
    for (int col = 0; col < s.cells; ++col) on += obs[17 + row * s.cells + col] > 0.0f;
  return on;
}
}  // namespace

TEST_CASE("crowd: members observe what the obstacle policy takes", "[crowd]") {
  Crowd c(db(), index(), 9, 1);
  CHECK(c.observation_size() == obstacle_observation_layout(ObstacleEnvConfig{}).size());
  CHECK(c.observation_layout().to_json() == obstacle_observation_layout(ObstacleEnvConfig{}).to_json());
  CHECK(c.size() == 9);
  CHECK(c.skin().size() == static_cast<size_t>(9 * db().joints() * 12));
  for (float v : c.skin()) REQUIRE(std::isfinite(v));
}

TEST_CASE("crowd: a member senses another just ahead of it, never itself", "[crowd]") {
  CrowdConfig cfg;
  cfg.spacing = 30.0f;  // far apart: nobody near anybody
  Crowd c(db(), index(), 4, 2, cfg);
  // Every member is idle on some frame of the first step (the stagger): observe each when it is.
  std::vector<int> seen_alone(4, -1);
  std::vector<float> a, obs;
  for (int f = 0; f < 12; ++f) {
    obs.resize(c.idle().size() * c.observation_size());
    c.observe_idle(obs.data());
    for (size_t k = 0; k < c.idle().size(); ++k) {
      std::vector<float> one(obs.begin() + k * c.observation_size(), obs.begin() + (k + 1) * c.observation_size());
      float total = 0;
      for (int i = 17; i < c.observation_size(); ++i) total += one[i];
      seen_alone[c.idle()[k]] = total > 0.0f;
    }
    a.resize(c.idle().size() * 12);
    c.baseline_idle(a.data());
    c.act_idle(a.data());
    c.play_frame();
  }
  for (int v : seen_alone) CHECK(v == 0);  // alone: an empty sensor (its own disc is not in it)

  // Two members 1.5 m apart along one's facing: the one behind sees the other ahead.
  CrowdConfig close;
  close.spacing = 1.5f;
  Crowd pair(db(), index(), 2, 3, close);
  const CrowdMember& m0 = pair.member(0);
  const Vec3 p0 = m0.matcher().root_position(), p1 = pair.member(1).matcher().root_position();
  const Vec3 to1 = m0.matcher().to_local(p1);
  INFO("member 1 in member 0's frame: " << to1.transpose() << ", distance " << (p1 - p0).norm());
  std::vector<float> o(pair.observation_size());
  m0.observe(o.data());
  float total = 0;
  for (int i = 17; i < pair.observation_size(); ++i) total += o[i];
  CHECK(total > 0.0f);
  if (to1.z() > 1.0f && std::abs(to1.x()) < 1.0f) CHECK(sensor_sum_ahead(o) > 0);
}

TEST_CASE("crowd: steps are staggered, so about one member in twelve acts on a frame", "[crowd]") {
  Crowd c(db(), index(), 120, 4);
  std::vector<int> counts;
  std::vector<float> a;
  for (int f = 0; f < 60; ++f) {
    counts.push_back(static_cast<int>(c.idle().size()));
    a.resize(c.idle().size() * 12);
    c.baseline_idle(a.data());
    c.act_idle(a.data());
    c.play_frame();
  }
  for (int f = 12; f < 60; ++f) CHECK(counts[f] <= 20);
  int total = 0;
  for (int f = 12; f < 60; ++f) total += counts[f];
  CHECK(total == Approx(120 * 4).epsilon(0.05));  // each member acted once per 0.2 s
}

TEST_CASE("crowd: members walk to their goals and collisions are counted when they start", "[crowd]") {
  Crowd c(db(), index(), 30, 5);
  play_baseline(c, 60 * 40);
  const CrowdStats& s = c.stats();
  CHECK(s.seconds == Approx(40.0).epsilon(1e-3));
  CHECK(s.arrivals > 30);
  CHECK(s.time_to_target > 1.0);
  CHECK(s.time_to_target < 15.0);
  CHECK(s.colliding_pairs <= s.collisions + 30);
  for (float v : c.roots()) REQUIRE(std::isfinite(v));
  for (float v : c.skin()) REQUIRE(std::isfinite(v));
  INFO("collisions " << s.collisions << ", arrivals " << s.arrivals << ", time to target " << s.time_to_target);
  // Two members sent through each other (head on, as wide as two people side by side) collide, once.
  CrowdConfig cfg;
  cfg.spacing = 4.0f;
  cfg.member_radius = 0.5f;
  Crowd pair(db(), index(), 2, 6, cfg);
  const Vec3 a = pair.member(0).matcher().root_position(), b = pair.member(1).matcher().root_position();
  pair.set_goal(0, b.x() + (b.x() - a.x()), b.z() + (b.z() - a.z()));
  pair.set_goal(1, a.x() - (b.x() - a.x()), a.z() - (b.z() - a.z()));
  int overlapping = 0;
  std::vector<float> act;
  for (int f = 0; f < 60 * 4; ++f) {
    act.resize(pair.idle().size() * 12);
    pair.baseline_idle(act.data());
    pair.act_idle(act.data());
    pair.play_frame();
    overlapping += pair.stats().colliding_pairs;
  }
  CHECK(overlapping > 0);
  CHECK(pair.stats().collisions >= 1);
  CHECK(pair.stats().collisions <= 3);
}

TEST_CASE("crowd: the same seed and actions play the same crowd, bad input is refused", "[crowd]") {
  Crowd a(db(), index(), 12, 7), b(db(), index(), 12, 7);
  play_baseline(a, 200);
  play_baseline(b, 200);
  CHECK(a.roots() == b.roots());
  CHECK(a.skin() == b.skin());
  CHECK_THROWS_AS(Crowd(db(), index(), 0, 1), std::invalid_argument);
  CHECK_THROWS_AS(a.set_goal(0, std::nanf(""), 0.0f), std::invalid_argument);
  // play_frame refuses to run while members wait for their actions.
  Crowd c(db(), index(), 3, 8);
  CHECK_THROWS_AS(c.play_frame(), std::logic_error);
  // NaN actions are rejected, the member plays on.
  std::vector<float> nan(c.idle().size() * 12, std::nanf(""));
  c.act_idle(nan.data());
  CHECK_NOTHROW(c.play_frame());
  for (float v : c.roots()) CHECK(std::isfinite(v));
}

TEST_CASE("crowd: foot lock switches for every member, skate drops with it", "[crowd][footlock]") {
  Crowd on(db(), index(), 10, 9), off(db(), index(), 10, 9);
  off.set_foot_lock(false);
  play_baseline(on, 60 * 20);
  play_baseline(off, 60 * 20);
  double skate_on = 0, skate_off = 0, played = 0;
  for (int i = 0; i < 10; ++i) {
    skate_on += on.display(i).skate_shown().mean_cm_per_frame();
    skate_off += off.display(i).skate_shown().mean_cm_per_frame();
    played += on.display(i).skate_played().mean_cm_per_frame();
  }
  CHECK(skate_off == Approx(played).epsilon(1e-6));  // same animation: off shows what plays
  CHECK(skate_on < 0.5 * skate_off);
  CHECK(on.roots() == off.roots());  // display only: the crowd moves the same
}
