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
  c = PlannerConfig{};
  c.hint_heading = true;  // without a tolerance it would do nothing
  CHECK_THROWS_WITH(planner_action(env, c, a), Catch::Contains("hint_heading needs hint_tolerance"));
}

TEST_CASE("planner with momentum still walks round the disc", "[env][planner]") {
  ObstacleEnv planned = blocked_scene();
  PlannerConfig c;
  c.momentum = 0.6f;
  const StepInfo info = run(planned, [&](ObstacleEnv& e, float* a) { planner_action(e, c, a); });
  CHECK(info.success);
}

TEST_CASE("planner with a hint takes the hinted side where both are as good", "[env][planner]") {
  // The disc sits on the straight line to the goal: passing left or right score about the same.
  const ObstacleEnv env = blocked_scene();
  float left_hint[ActionLayout::kSize], right_hint[ActionLayout::kSize];
  baseline_action(env.matcher(), Vec3(2.0f, 0.0f, 2.5f), {}, left_hint);  // +x is the character's left
  baseline_action(env.matcher(), Vec3(-2.0f, 0.0f, 2.5f), {}, right_hint);
  float plain[ActionLayout::kSize], left[ActionLayout::kSize], right[ActionLayout::kSize];
  PlannerConfig c;
  planner_action(env, c, plain);
  float ignored[ActionLayout::kSize];
  planner_action(env, c, ignored, left_hint);  // hint_tolerance 0: the hint changes nothing
  CHECK(std::equal(plain, plain + ActionLayout::kSize, ignored));
  c.hint_tolerance = 1.0f;
  planner_action(env, c, left, left_hint);
  planner_action(env, c, right, right_hint);
  // Action dims 0..5 are the (x, z) future positions; x of the +60-frame point is dim 4.
  INFO("x at +60 frames: left hint " << left[4] << ", right hint " << right[4]);
  CHECK(left[4] > right[4]);
  c.hint_tolerance = -1.0f;
  CHECK_THROWS_AS(planner_action(env, c, left, left_hint), std::invalid_argument);
}

TEST_CASE("planner with hint_heading keeps a good enough hinted heading", "[env][planner]") {
  const ObstacleEnv env = blocked_scene();  // the disc is straight ahead; 50 deg left is clear
  const float h = 50.0f * 3.14159265f / 180.0f;
  float hint[ActionLayout::kSize];
  baseline_action(env.matcher(), Vec3(3.0f * std::sin(h), 0.0f, 3.0f * std::cos(h)), {}, hint);
  auto heading_deg = [&](const float* action) {  // of the +60-frame point, root frame (+x left)
    float raw[ActionLayout::kSize];
    decode_action(env.matcher().database(), action, raw);
    return std::atan2(raw[4], raw[5]) * 180.0f / 3.14159265f;
  };
  PlannerConfig c;
  c.hint_tolerance = 5.0f;  // everything that does not collide is as good
  float snapped[ActionLayout::kSize], kept[ActionLayout::kSize];
  planner_action(env, c, snapped, hint);
  c.hint_heading = true;
  planner_action(env, c, kept, hint);
  float played[ActionLayout::kSize];  // the hint as the env would play it (clamped to the database)
  REQUIRE(sanitize_action(env.matcher().database(), hint, played));
  INFO("hint " << heading_deg(played) << " deg, snapped " << heading_deg(snapped) << ", kept " << heading_deg(kept));
  CHECK(std::equal(kept, kept + ActionLayout::kSize, played));  // the label is the hint itself
  CHECK(std::abs(heading_deg(snapped) - heading_deg(played)) > 1.0f);
}

TEST_CASE("planner candidates: every candidate's action and score, the best is the planner's action", "[env][planner]") {
  const ObstacleEnv env = blocked_scene();
  PlannerConfig c;
  c.momentum = 0.6f;
  const int k = planner_candidate_count(c);
  REQUIRE(k == static_cast<int>(c.speeds.size() * c.heading_offsets_deg.size()) + 1);
  std::vector<float> actions(static_cast<size_t>(k) * ActionLayout::kSize), scores(k);
  planner_candidates(env, c, actions.data(), scores.data());
  // Candidate 0 heads straight for the goal, into the disc: a collision. The stop (last) does not collide.
  CHECK(scores[0] < -c.collision_cost * 0.5f);
  CHECK(scores[k - 1] > -c.collision_cost * 0.5f);
  const int best = static_cast<int>(std::max_element(scores.begin(), scores.end()) - scores.begin());
  CHECK(scores[best] > scores[k - 1]);  // walking round beats standing
  float chosen[ActionLayout::kSize];
  planner_action(env, c, chosen);
  CHECK(std::equal(chosen, chosen + ActionLayout::kSize, &actions[static_cast<size_t>(best) * ActionLayout::kSize]));
  // Without the stop candidate there is one fewer.
  c.stop_candidate = false;
  CHECK(planner_candidate_count(c) == k - 1);
}
