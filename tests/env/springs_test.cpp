#include <catch2/catch.hpp>

#include <cmath>

#include "shared/matcher/spring.h"

using namespace mmrl;

TEST_CASE("velocity spring reaches the desired velocity without overshoot", "[env][springs]") {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  const Vec3 desired(1.5f, 0.0f, 0.0f);
  float last_v = 0.0f;
  for (int i = 0; i < 120; ++i) {
    velocity_spring_update(p, v, a, desired, 0.27f, 1.0f / 60.0f);
    CHECK(v.x() >= last_v - 1e-6f);  // critically damped: monotone
    CHECK(v.x() <= desired.x() + 1e-5f);
    last_v = v.x();
  }
  CHECK(v.x() == Approx(desired.x()).margin(1e-2));
  // Exact integration: one big step equals many small ones.
  Vec3 p1 = Vec3::Zero(), v1 = Vec3::Zero(), a1 = Vec3::Zero();
  velocity_spring_update(p1, v1, a1, desired, 0.27f, 2.0f);
  CHECK(p1.x() == Approx(p.x()).epsilon(1e-3));
  CHECK(v1.x() == Approx(v.x()).epsilon(1e-3));
}

TEST_CASE("rotation spring turns towards the goal heading", "[env][springs]") {
  Quat goal = quat_from_heading(1.2f);
  Quat x = Quat::Identity();
  Vec3 w = Vec3::Zero();
  Quat half = x;
  Vec3 wh = w;
  rotation_spring_update(half, wh, goal, 0.27f, 0.27f);
  rotation_spring_update(x, w, goal, 0.27f, 3.0f);
  CHECK(heading_of(x) == Approx(1.2f).margin(1e-3));
  CHECK(heading_of(half) > 0.0f);
  CHECK(heading_of(half) < 1.2f);
  CHECK(w.norm() < 1e-2f);
}
