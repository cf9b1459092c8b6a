#include <catch2/catch.hpp>

#include "pose_database.h"
#include "shared/matcher/matcher.h"
#include "shared/matcher/spring.h"

using namespace mmrl;

namespace {

float max_joint_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  float d = 0;
  for (size_t j = 0; j < a.size(); ++j) d = std::max(d, (a[j] - b[j]).norm());
  return d;
}

// Joint positions in the root's frame.
std::vector<Vec3> local_pose(const Matcher& m) {
  std::vector<Vec3> p;
  for (const Vec3& w : m.world_positions()) p.push_back(m.to_local(w));
  return p;
}

// Largest per-frame joint movement of plain playback from `frame` (no transitions).
float playback_speed_bound(const Database& db, const SearchIndex& index, int frame) {
  MatcherConfig c;
  c.search_interval = 0;
  Matcher m(db, index, c);
  m.reset(frame, Vec3::Zero(), 0);
  float worst = 0;
  for (int i = 0; i < 60; ++i) {
    auto before = m.world_positions();
    m.advance(1.0f / 60.0f);
    worst = std::max(worst, max_joint_distance(before, m.world_positions()));
  }
  return worst;
}

}  // namespace

TEST_CASE("decay_spring_damper_exact decays to zero", "[matcher]") {
  Vec3 x(1, -2, 0.5f), v(3, 0, 0);
  for (int i = 0; i < 60; ++i) decay_spring_damper_exact(x, v, 0.1f, 1.0f / 60.0f);
  CHECK(x.norm() < 0.02f);
  Vec3 y(1, 0, 0), w(0, 0, 0);
  decay_spring_damper_exact(y, w, 0.1f, 0.1f);  // critically damped from rest: about 0.6 after one halflife
  CHECK(y.x() > 0.5f);
  CHECK(y.x() < 0.7f);
}

TEST_CASE("transitions are inertialized: no pose jump, offsets fade within a second", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0;
  Matcher m(db, index, c);
  const int src = 100, dst = 2 * 400 + 150;  // clip 2 is bent far forward
  m.reset(src, Vec3(1, 0, 1), 0.4f);
  for (int i = 0; i < 10; ++i) m.advance(1.0f / 60.0f);

  // How far the pose would jump without inertialization.
  Matcher plain(db, index, c);
  plain.reset(dst, m.root_position(), m.root_yaw());
  const float jump = max_joint_distance(m.world_positions(), plain.world_positions());
  const float bound = std::max(playback_speed_bound(db, index, src), playback_speed_bound(db, index, dst));
  REQUIRE(jump > 0.3f);

  auto before = m.world_positions();
  m.transition_to(dst);
  CHECK(m.frame() == dst);
  CHECK(m.transitions() == 1);
  CHECK(max_joint_distance(before, m.world_positions()) < 1e-4f);  // same instant, same pose

  float worst = 0;
  for (int i = 0; i < 60; ++i) {
    auto prev = m.world_positions();
    m.advance(1.0f / 60.0f);
    worst = std::max(worst, max_joint_distance(prev, m.world_positions()));
  }
  INFO("jump " << jump << " playback bound " << bound << " worst per-frame " << worst);
  CHECK(worst < 1.5f * bound + 0.05f * jump);
  CHECK(worst < 0.3f * jump);

  // After 1 s the offsets have decayed: the pose is the database's own.
  Matcher fresh(db, index, c);
  fresh.reset(m.frame(), m.root_position(), m.root_yaw());
  CHECK(max_joint_distance(local_pose(m), local_pose(fresh)) < 0.02f * jump);
}

TEST_CASE("back-to-back transitions stay continuous", "[matcher]") {
  Database db = test::pose_database();
  SearchIndex index(db);
  MatcherConfig c;
  c.search_interval = 0;
  Matcher m(db, index, c);
  m.reset(50, Vec3::Zero(), 0);
  const int targets[] = {850, 420, 1250, 900, 30};
  for (int t : targets) {
    for (int i = 0; i < 3; ++i) m.advance(1.0f / 60.0f);
    auto before = m.world_positions();
    m.transition_to(t);
    CHECK(max_joint_distance(before, m.world_positions()) < 1e-4f);
  }
  for (const Vec3& p : m.world_positions()) CHECK(p.allFinite());
}
