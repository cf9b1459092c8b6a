#include <catch2/catch.hpp>

#include <cmath>

#include "pose_database.h"
#include "shared/matcher/matcher.h"

using namespace mmrl;

namespace {
test::PoseDatabaseOptions constant_motion(Vec3 v, Vec3 w) {
  test::PoseDatabaseOptions o;
  o.constant_root_motion = true;
  o.root_velocity = v;
  o.root_angular_velocity = w;
  return o;
}
MatcherConfig no_auto_search() {
  MatcherConfig c;
  c.search_interval = 0.0f;
  return c;
}
}  // namespace

TEST_CASE("constant local velocity moves the root along its facing", "[matcher]") {
  Database db = test::pose_database(constant_motion(Vec3(0, 0, 1), Vec3::Zero()));
  SearchIndex index(db);
  Matcher m(db, index, no_auto_search());
  const float yaw = 0.5f;
  for (float step : {1.0f / 60.0f, 1.0f / 144.0f, 1.0f}) {
    m.reset(350, Vec3(1, 0, 2), yaw);  // 350: close to the clip end (400), so forced searches happen too
    for (float t = 0; t < 1.0f - 1e-4f; t += step) m.advance(step);
    Vec3 expected = Vec3(1, 0, 2) + Vec3(std::sin(yaw), 0, std::cos(yaw));
    INFO("step " << step);
    CHECK((m.root_position() - expected).norm() < 1e-3f);
    CHECK(m.root_yaw() == Approx(yaw).margin(1e-4));
  }
  CHECK(m.searches() > 0);  // the clip end was crossed, root motion did not care
}

TEST_CASE("constant angular velocity turns the root", "[matcher]") {
  Database db = test::pose_database(constant_motion(Vec3::Zero(), Vec3(0, 1, 0)));
  SearchIndex index(db);
  Matcher m(db, index, no_auto_search());
  m.reset(10, Vec3::Zero(), 0.2f);
  for (int i = 0; i < 60; ++i) m.advance(1.0f / 60.0f);
  CHECK(m.root_yaw() == Approx(1.2f).margin(1e-3));
  CHECK(m.root_position().norm() < 1e-6f);

  // Walking while turning follows the circle of radius v / w.
  Database arc_db = test::pose_database(constant_motion(Vec3(0, 0, 1), Vec3(0, 1, 0)));
  SearchIndex arc_index(arc_db);
  Matcher a(arc_db, arc_index, no_auto_search());
  const float y0 = 0.2f;
  a.reset(10, Vec3::Zero(), y0);
  a.advance(1.0f);
  Vec3 expected(std::cos(y0) - std::cos(y0 + 1), 0, std::sin(y0 + 1) - std::sin(y0));
  CHECK((a.root_position() - expected).norm() < 1e-3f);
  CHECK(a.root_yaw() == Approx(y0 + 1).margin(1e-3));
}

TEST_CASE("to_local and to_world are inverse", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  Matcher m(db, index);
  m.reset(5, Vec3(3, 0, -1), 1.3f);
  Vec3 p(0.4f, 0.0f, 2.0f);
  CHECK((m.to_local(m.to_world(p)) - p).norm() < 1e-5f);
  // The point straight ahead (+Z local) lies along the facing.
  Vec3 ahead = m.to_world(Vec3(0, 0, 1));
  CHECK((ahead - Vec3(3 + std::sin(1.3f), 0, -1 + std::cos(1.3f))).norm() < 1e-5f);
  CHECK(m.to_local(Vec3(3, 0, -1)).norm() < 1e-6f);
}

TEST_CASE("fast path root motion equals the full path's", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  MatcherConfig full, fast;
  fast.full_pose = false;
  Matcher a(db, index, full), b(db, index, fast);
  a.reset(20, Vec3(0.5f, 0, 0), 0.3f);
  b.reset(20, Vec3(0.5f, 0, 0), 0.3f);
  CHECK(b.world_positions().empty());
  std::mt19937_64 rng(3);
  std::normal_distribution<float> normal(0.0f, 0.5f);
  for (int step = 0; step < 100; ++step) {
    float t[12];
    for (float& v : t) v = normal(rng);
    if (step % 2 == 0) {
      a.set_trajectory(t), b.set_trajectory(t);
    } else {
      a.search_and_transition(t), b.search_and_transition(t);
    }
    a.advance(0.2f);
    b.advance(0.2f);
    REQUIRE(a.frame() == b.frame());
    REQUIRE(a.root_position() == b.root_position());
    REQUIRE(a.root_rotation().coeffs() == b.root_rotation().coeffs());
  }
  CHECK(a.transitions() == b.transitions());
  CHECK(a.transitions() > 10);
}
