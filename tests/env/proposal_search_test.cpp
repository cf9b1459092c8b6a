#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/env/action_codec.h"
#include "shared/env/proposal_search.h"

using namespace mmrl;
using mmrl::test::blocked_scene;
using mmrl::test::disc;
using mmrl::test::env_database;
using mmrl::test::env_index;

namespace {

constexpr int A = ActionLayout::kSize;

// The baseline's action towards a world point: straight (into the disc), left or right of it.
std::vector<float> towards(const ObstacleEnv& env, float x, float z) {
  std::vector<float> a(A);
  baseline_action(env.matcher(), Vec3(x, 0.0f, z), {}, a.data());
  return a;
}

std::vector<float> played(const ObstacleEnv& env, const std::vector<float>& a) {  // clamped as the env plays it
  std::vector<float> p(A);
  REQUIRE(sanitize_action(env.matcher().database(), a.data(), p.data()));
  return p;
}

PlannerConfig look() {
  PlannerConfig c;
  c.speeds = {1.6f};
  return c;
}

}  // namespace

TEST_CASE("proposal choice: a first proposal that survives is played, the rest are not looked at", "[env][search]") {
  const ObstacleEnv env = blocked_scene();
  const std::vector<float> left = towards(env, 2.0f, 1.0f), straight = towards(env, 0.0f, 5.0f);
  std::vector<float> list = left;
  list.insert(list.end(), straight.begin(), straight.end());
  float out[A];
  CHECK(choose_safe_proposal(env, look(), list.data(), 2, out) == 0);
  CHECK(std::vector<float>(out, out + A) == played(env, left));
}

TEST_CASE("proposal choice: a first proposal into a disc gives way to the best of the others", "[env][search]") {
  const ObstacleEnv env = blocked_scene();
  const std::vector<float> straight = towards(env, 0.0f, 5.0f), back = towards(env, 0.0f, -3.0f),
                           left = towards(env, 2.0f, 1.0f);
  std::vector<float> list = straight;
  list.insert(list.end(), back.begin(), back.end());  // safe, but away from the goal
  list.insert(list.end(), left.begin(), left.end());  // safe and on towards it: scores best
  float out[A];
  CHECK(choose_safe_proposal(env, look(), list.data(), 3, out) == 2);
  CHECK(std::vector<float>(out, out + A) == played(env, left));
  // Alone, the colliding proposal is still played (nothing else was proposed).
  CHECK(choose_safe_proposal(env, look(), straight.data(), 1, out) == 0);
}

TEST_CASE("proposal choice: proposals that are not finite are skipped", "[env][search]") {
  const ObstacleEnv env = blocked_scene();
  std::vector<float> list(A, std::numeric_limits<float>::quiet_NaN());
  const std::vector<float> left = towards(env, 2.0f, 1.0f);
  float out[A] = {0};
  CHECK(choose_safe_proposal(env, look(), list.data(), 1, out) == -1);
  CHECK(out[0] == 0.0f);  // nothing written
  list.insert(list.end(), left.begin(), left.end());
  CHECK(choose_safe_proposal(env, look(), list.data(), 2, out) == 1);
  PlannerConfig no_speed = look();
  no_speed.speeds.clear();
  CHECK_THROWS_AS(choose_safe_proposal(env, no_speed, list.data(), 2, out), std::invalid_argument);
}

TEST_CASE("proposal search: samples round an action into a disc keep the character clear of it", "[env][search]") {
  ObstacleEnv straight = blocked_scene(), searched = blocked_scene();
  ProposalSearchConfig c;
  c.std_unit = 1.0f;  // the proposer insists on the disc at every step: its samples must reach past it
  std::mt19937_64 rng(7);
  int replaced = 0;
  StepInfo plain, info;
  float a[A], out[A];
  for (int k = 0; k < 150 && !plain.done; ++k) {
    baseline_action(straight.matcher(), straight.goal(), {}, a);
    plain = straight.step(a);
  }
  for (int k = 0; k < 150 && !info.done; ++k) {
    baseline_action(searched.matcher(), searched.goal(), {}, a);  // the proposer walks straight at the disc
    replaced += search_proposals(searched, c, a, rng, out) > 0 ? 1 : 0;
    info = searched.step(out);
  }
  CHECK(plain.collision);
  INFO("collision " << info.collision << ", steps " << searched.steps() << ", samples played " << replaced);
  CHECK_FALSE(info.collision);  // 30 s clear of a disc the proposer walks straight at (it never gets round:
  CHECK(replaced > 0);          // that takes a proposer that means to, as in the choice tests above)
}

TEST_CASE("proposal search: seeded samples, one proposal is the action, errors", "[env][search]") {
  const ObstacleEnv env = blocked_scene();
  const std::vector<float> straight = towards(env, 0.0f, 5.0f);
  ProposalSearchConfig c;
  float x[A], y[A];
  std::mt19937_64 r1(3), r2(3);
  CHECK(search_proposals(env, c, straight.data(), r1, x) == search_proposals(env, c, straight.data(), r2, y));
  CHECK(std::equal(x, x + A, y));
  c.proposals = 1;  // no samples: the action itself, even into the disc
  CHECK(search_proposals(env, c, straight.data(), r1, x) == 0);
  CHECK(std::vector<float>(x, x + A) == played(env, straight));
  std::vector<float> nan(A, std::numeric_limits<float>::quiet_NaN());
  c = ProposalSearchConfig{};
  CHECK_THROWS_WITH(search_proposals(env, c, nan.data(), r1, x), Catch::Contains("not finite"));
  c.proposals = 0;
  CHECK_THROWS_AS(search_proposals(env, c, straight.data(), r1, x), std::invalid_argument);
  c = ProposalSearchConfig{};
  c.std_unit = -1.0f;
  CHECK_THROWS_AS(search_proposals(env, c, straight.data(), r1, x), std::invalid_argument);
}

TEST_CASE("action unit scale: half the database range of each action dim", "[env][search]") {
  const Database& db = env_database();
  float s[A];
  action_unit_scale(db, s);
  for (int j = 0; j < A; ++j) {
    const int k = feature::kTrajectoryBegin + j;
    CHECK(s[j] == Approx(std::max(1e-3f, 0.5f * (db.feature_max[k] - db.feature_min[k]))));
  }
}

