// ObstacleEnv::continue_episode: the page's new episode from where the character stands.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "env_fixture.h"
#include "shared/env/baseline.h"
#include "shared/env/obstacle_env.h"

using namespace mmrl;
using mmrl::test::env_database;
using mmrl::test::env_index;

namespace {

Vec2 ground(const Vec3& v) { return Vec2(v.x(), v.z()); }

// Plays the obstacle-blind baseline towards the env's goal until the episode ends (as the page's
// episodes end: a collision, mostly, at level 10) or max_steps steps.
StepInfo play_baseline(ObstacleEnv& env, int max_steps) {
  StepInfo info;
  float action[ActionLayout::kSize];
  for (int s = 0; s < max_steps && !info.done; ++s) {
    baseline_action(env.matcher(), env.goal(), BaselineConfig{}, action);
    info = env.step(action);
  }
  return info;
}

// What continue_episode promises about the episode it starts from root `root`.
void check_continued(const ObstacleEnv& env, const Vec2& root, const Vec2& goal_offset_bound) {
  const ObstacleEnvConfig& c = env.config();
  CHECK(env.steps() == 0);
  CHECK(env.arena_centre() == root);
  CHECK(env.obstacles().size() == static_cast<size_t>(c.field.count));
  CHECK_FALSE(env.colliding());
  const Vec2 g = ground(env.goal());
  CHECK(env.goal().y() == 0.0f);
  CHECK(std::abs(g.x() - root.x()) <= goal_offset_bound.x());
  CHECK(std::abs(g.y() - root.y()) <= goal_offset_bound.y());
  const float lim = 0.5f * c.field.arena;
  for (const Obstacle& o : env.obstacles()) {
    // The clear zone of reset, around the character: no disc overlaps it (1.5 m > its 0.3 m radius).
    CHECK((o.position - root).norm() >= o.radius + c.field.start_clearance);
    CHECK((o.position - root).norm() > o.radius + c.character_radius);
    CHECK((o.position - g).norm() >= o.radius + c.field.goal_clearance);
    CHECK(std::abs(o.position.x() - root.x()) <= lim - o.radius);
    CHECK(std::abs(o.position.y() - root.y()) <= lim - o.radius);
    CHECK(o.velocity.norm() <= curriculum_level(c.level).speed_factor * c.field.max_speed + 1e-5f);
  }
}

}  // namespace

TEST_CASE("continue_episode: the next episode starts at the old root, pose kept, no disc on the character",
          "[env][obstacles][continue]") {
  ObstacleEnv env(env_database(), env_index());  // level 10
  const CurriculumLevel lv = curriculum_level(env.level());
  int far_starts = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed);
    env.reset(rng);
    const StepInfo ended = play_baseline(env, 60);
    // The pose the episode ended in.
    const Vec3 root = env.matcher().root_position();
    const float yaw = env.matcher().root_yaw();
    const int frame = env.matcher().frame();
    const std::vector<float> feature(env.matcher().current_feature(), env.matcher().current_feature() + feature::kDims);
    far_starts += ground(root).norm() > 1.0f;
    INFO("seed " << seed << ": ended with collision " << ended.collision << ", success " << ended.success
                 << ", root " << root.x() << ", " << root.z());

    env.continue_episode(rng);
    CHECK(env.matcher().root_position() == root);  // no teleport
    CHECK(env.matcher().root_yaw() == yaw);
    CHECK(env.matcher().frame() == frame);
    CHECK(std::vector<float>(env.matcher().current_feature(), env.matcher().current_feature() + feature::kDims) ==
          feature);
    const Vec2 r = ground(root);
    check_continued(env, r, Vec2::Constant(0.5f * lv.goal_area));
    CHECK((ground(env.goal()) - r).norm() >= env.config().goal_min_distance);

    // The episode plays on: the discs bounce off the walls of the arena around the new start.
    play_baseline(env, 40);
    for (const Obstacle& o : env.obstacles()) {
      CHECK(std::abs(o.position.x() - r.x()) <= 0.5f * env.config().field.arena - o.radius + 1e-4f);
      CHECK(std::abs(o.position.y() - r.y()) <= 0.5f * env.config().field.arena - o.radius + 1e-4f);
    }
  }
  CHECK(far_starts >= 4);  // the continued episodes did start away from the origin
}

TEST_CASE("continue_episode towards a given goal keeps the discs clear of it", "[env][obstacles][continue]") {
  ObstacleEnv env(env_database(), env_index());
  std::mt19937_64 rng(11);
  env.reset(rng);
  play_baseline(env, 30);
  const Vec3 root = env.matcher().root_position();
  const Vec3 goal = root + Vec3(-3.0f, 0.4f, 2.5f);  // a click; the goal lies on the ground
  env.continue_episode(rng, goal);
  CHECK(env.goal().x() == goal.x());
  CHECK(env.goal().z() == goal.z());
  check_continued(env, ground(root), Vec2(3.0f, 2.5f));
  CHECK_THROWS_AS(env.continue_episode(rng, Vec3(NAN, 0.0f, 1.0f)), std::invalid_argument);
}

TEST_CASE("reset after a continued episode is reset as before, and a copy plays the continued world",
          "[env][obstacles][continue]") {
  ObstacleEnv a(env_database(), env_index()), fresh(env_database(), env_index());
  std::mt19937_64 ra(4);
  a.reset(ra);
  play_baseline(a, 25);
  a.continue_episode(ra);
  // A copy (the planner's, the run-time search's) is the same world: same frames, same discs.
  ObstacleEnv copy = a;
  play_baseline(a, 10);
  play_baseline(copy, 10);
  CHECK(copy.matcher().root_position() == a.matcher().root_position());
  REQUIRE(copy.obstacles().size() == a.obstacles().size());
  for (size_t i = 0; i < a.obstacles().size(); ++i) CHECK(copy.obstacles()[i].position == a.obstacles()[i].position);

  std::mt19937_64 r1(9), r2(9);
  a.reset(r1);
  fresh.reset(r2);
  CHECK(a.arena_centre() == Vec2::Zero());
  CHECK(a.matcher().root_position() == fresh.matcher().root_position());
  CHECK(a.goal() == fresh.goal());
  REQUIRE(a.obstacles().size() == fresh.obstacles().size());
  for (size_t i = 0; i < a.obstacles().size(); ++i) {
    CHECK(a.obstacles()[i].position == fresh.obstacles()[i].position);
    CHECK(a.obstacles()[i].velocity == fresh.obstacles()[i].velocity);
  }
}
