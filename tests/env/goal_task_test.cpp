#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "shared/env/goal_task.h"

using namespace mmrl;

TEST_CASE("sample_goal: inside the square, never closer than the min distance", "[env][goal]") {
  std::mt19937_64 g(3);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 goal = sample_goal(6.0f, 2.5f, g);
    CHECK(std::abs(goal.x()) <= 3.0f);
    CHECK(std::abs(goal.z()) <= 3.0f);
    CHECK(goal.y() == 0.0f);
    CHECK(goal.norm() >= 2.5f);
  }
}

TEST_CASE("finish_goal_step: success pays the bonus unless the action was rejected, timeout at max_steps",
          "[env][goal]") {
  StepInfo reached;
  reached.reward = 0.5f;
  finish_goal_step(0.3f, 7, 0.5f, 100.0f, 200, reached);
  CHECK(reached.success);
  CHECK(reached.done);
  CHECK_FALSE(reached.timeout);
  CHECK(reached.reward == Approx(100.5f));

  StepInfo rejected;
  rejected.action_invalid = true;
  finish_goal_step(0.3f, 7, 0.5f, 100.0f, 200, rejected);
  CHECK(rejected.success);
  CHECK(rejected.reward == 0.0f);

  StepInfo late;
  finish_goal_step(3.0f, 200, 0.5f, 100.0f, 200, late);
  CHECK(late.timeout);
  CHECK(late.done);
  CHECK_FALSE(late.success);

  StepInfo going;
  finish_goal_step(3.0f, 199, 0.5f, 100.0f, 200, going);
  CHECK_FALSE(going.done);
  CHECK_FALSE(going.timeout);
}
