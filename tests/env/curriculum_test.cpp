#include <catch2/catch.hpp>

#include "shared/env/curriculum.h"

using namespace mmrl;

TEST_CASE("curriculum levels: speed x0..x1 and goal area 5..10 m", "[env][curriculum]") {
  for (int k = 0; k <= kCurriculumMaxLevel; ++k) {
    const CurriculumLevel l = curriculum_level(k);
    CHECK(l.speed_factor == Approx(0.1f * k));
    CHECK(l.goal_area == Approx(5.0f + 0.5f * k));
  }
  CHECK_THROWS_AS(curriculum_level(-1), std::invalid_argument);
  CHECK_THROWS_AS(curriculum_level(11), std::invalid_argument);
}

TEST_CASE("curriculum promotion: more than 40% successes -> next level, capped at 10", "[env][curriculum]") {
  Curriculum c;
  REQUIRE(c.level == 0);
  CHECK_FALSE(c.end_iteration(0.4));  // not strictly above
  CHECK(c.level == 0);
  CHECK_FALSE(c.end_iteration(10, 4));
  CHECK(c.end_iteration(0.41));
  CHECK(c.level == 1);
  CHECK(c.end_iteration(10, 5));
  CHECK(c.level == 2);
  CHECK_FALSE(c.end_iteration(0, 0));  // no episode ended: nothing to judge
  CHECK(c.level == 2);
  for (int i = 0; i < 20; ++i) c.end_iteration(1.0);
  CHECK(c.level == kCurriculumMaxLevel);
  CHECK_FALSE(c.end_iteration(1.0));
  CHECK_THROWS_AS(c.end_iteration(2, 3), std::invalid_argument);
}

TEST_CASE("no curriculum: level 10 from the start, never changes", "[env][curriculum]") {
  Curriculum c(false);
  CHECK(c.level == kCurriculumMaxLevel);
  CHECK_FALSE(c.end_iteration(1.0));
  CHECK(c.level == kCurriculumMaxLevel);
  Curriculum restored;
  restored.set_level(7);
  CHECK(restored.level == 7);
  CHECK_THROWS_AS(restored.set_level(12), std::invalid_argument);
}
