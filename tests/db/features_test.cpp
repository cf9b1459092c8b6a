// Raw features, root extraction and root motion against hand-computed values.
#include <catch2/catch.hpp>

#include "shared/db/database.h"
#include "test_motion.h"

using namespace mmrl;

namespace {

Database straight_db(float yaw, const Vec3& start = Vec3::Zero(), int frames = 180) {
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::straight_walk(m.skeleton, frames, 1.0f, yaw, start));
  DatabaseBuildOptions o;
  o.mirror = false;
  return build_database(m, test::leg_roles(), o);
}

std::array<float, 27> raw(const Database& db, int f) {
  std::array<float, 27> v;
  compute_raw_features(db, f, v.data());
  return v;
}

}  // namespace

TEST_CASE("simulation root is prepended and roles shift by one", "[db][features]") {
  Database db = straight_db(0.0f);
  REQUIRE(db.joints() == 12);
  CHECK(db.skeleton.names[0] == "root");
  CHECK(db.skeleton.parents[0] == -1);
  CHECK(db.skeleton.parents[1] == 0);   // hips hang off the root
  CHECK(db.skeleton.parents[4] == 3);   // LeftFoot -> LeftLeg, both shifted
  CHECK(db.roles.hips == 1);
  CHECK(db.roles.left_foot == 4);
  CHECK(db.roles.right_toe == 9);
  CHECK(db.frames == 180);
  CHECK(db.rotations.size() == size_t(180) * 12);
}

TEST_CASE("straight walk at 1 m/s: hand-computed raw features", "[db][features]") {
  Database db = straight_db(0.0f);
  for (int f : {0, 30, 60, 119}) {
    INFO("frame " << f);
    // Root: hips on the ground, facing +Z; hips local to it sit 0.9 m up.
    CHECK(db.root_positions[f].x() == Approx(0).margin(1e-4));
    CHECK(db.root_positions[f].y() == 0.0f);
    CHECK(db.root_positions[f].z() == Approx(f / 60.0).margin(1e-4));
    CHECK(heading_of(db.root_rotations[f]) == Approx(0).margin(1e-4));
    CHECK((db.hip_positions[f] - Vec3(0, 0.9f, 0)).norm() < 1e-4f);
    CHECK((db.root_velocities[f] - Vec3(0, 0, 1)).norm() < 1e-3f);
    CHECK(db.root_angular_velocities[f].norm() < 1e-3f);

    auto v = raw(db, f);
    const float expect[27] = {0.1f, 0.05f, 0,  -0.1f, 0.05f, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1,
                              0,    1 / 3.0f, 0, 2 / 3.0f, 0,  1, 0, 1, 0, 1, 0, 1};
    for (int d = 0; d < 27; ++d) {
      INFO("dim " << d);
      CHECK(v[d] == Approx(expect[d]).margin(1e-3));
    }
  }
}

TEST_CASE("trajectory look-ahead is clamped at the clip end", "[db][features]") {
  Database db = straight_db(0.0f);
  auto v = raw(db, 150);  // +20 ok (frame 170), +40 and +60 clamp to frame 179
  CHECK(v[feature::kTrajPos + 1] == Approx(20 / 60.0).margin(1e-3));
  CHECK(v[feature::kTrajPos + 3] == Approx(29 / 60.0).margin(1e-3));
  CHECK(v[feature::kTrajPos + 5] == Approx(29 / 60.0).margin(1e-3));
}

TEST_CASE("features are local: a turned, moved character gives the same features", "[db][features]") {
  Database a = straight_db(0.0f);
  Database b = straight_db(float(M_PI) / 2, Vec3(3, 0, -2));
  CHECK(heading_of(b.root_rotations[40]) == Approx(M_PI / 2).margin(1e-3));
  for (int f : {0, 50, 100, 170}) {
    auto va = raw(a, f), vb = raw(b, f);
    for (int d = 0; d < 27; ++d) {
      INFO("frame " << f << " dim " << d);
      CHECK(vb[d] == Approx(va[d]).margin(1e-3));
    }
    CHECK((b.root_velocities[f] - a.root_velocities[f]).norm() < 1e-3f);
  }
}

TEST_CASE("root facing follows the body while turning in place", "[db][features]") {
  const float rate = 1.0f;  // rad/s to the left
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::make_clip(m.skeleton, "spin", 240, [&](int f, Vec3* P, Quat* R) {
    P[0] = Vec3(0, 0.9f, 0);
    R[0] = quat_from_heading(rate * f / 60.0f);
  }));
  DatabaseBuildOptions o;
  o.mirror = false;
  Database db = build_database(m, test::leg_roles(), o);
  for (int f = 60; f < 180; f += 20) {
    INFO("frame " << f);
    CHECK(heading_of(db.root_rotations[f]) == Approx(std::remainder(rate * f / 60.0, 2 * M_PI)).margin(2e-2));
    CHECK(db.root_angular_velocities[f].y() == Approx(rate).margin(2e-2));
    CHECK(std::abs(db.root_angular_velocities[f].x()) < 1e-3f);
    auto v = raw(db, f);
    for (int i = 0; i < 3; ++i) {
      const float ang = rate * feature::kTrajectoryOffsets[i] / 60.0f;
      CHECK(v[feature::kTrajDir + 2 * i] == Approx(std::sin(ang)).margin(2e-2));
      CHECK(v[feature::kTrajDir + 2 * i + 1] == Approx(std::cos(ang)).margin(2e-2));
    }
    // Spinning on the spot: the hips do not move.
    CHECK(Vec3(v[12], v[13], v[14]).norm() < 1e-3f);
  }
}

TEST_CASE("integrating the root velocities reproduces the root path", "[db][features]") {
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::varied_walk(m.skeleton, 400));
  DatabaseBuildOptions o;
  o.mirror = false;
  Database db = build_database(m, test::leg_roles(), o);
  Vec3 p = db.root_positions[0];
  Quat q = db.root_rotations[0];
  for (int f = 0; f + 1 < db.frames; ++f) {
    p += q * db.root_velocities[f] / db.fps;
    q = (q * quat_from_scaled_angle_axis(db.root_angular_velocities[f] / db.fps)).normalized();
  }
  CHECK((p - db.root_positions.back()).norm() < 1e-2f);
  CHECK(std::abs(std::remainder(heading_of(q) - heading_of(db.root_rotations.back()), 2 * M_PI)) < 1e-2);
}

TEST_CASE("bad input is rejected with a message", "[db][features]") {
  Motion m;
  m.skeleton = test::leg_skeleton();
  RoleMap roles = test::leg_roles();
  CHECK_THROWS_WITH(build_database(m, roles), Catch::Contains("no clips"));
  m.clips.push_back(test::straight_walk(m.skeleton, 100, 1.0f, 0.0f));
  RoleMap missing = roles;
  missing.left_foot = -1;
  CHECK_THROWS_WITH(build_database(m, missing), Catch::Contains("left_foot"));
  Motion wrong = m;
  wrong.clips[0].rotations.pop_back();
  CHECK_THROWS_WITH(build_database(wrong, roles), Catch::Contains("wrong size"));
  Motion rate = m;
  rate.clips.push_back(m.clips[0]);
  rate.clips[1].fps = 30.0f;
  CHECK_THROWS_WITH(build_database(rate, roles), Catch::Contains("fps"));
  Database db = build_database(m, roles, DatabaseBuildOptions{false});
  float out[27];
  CHECK_THROWS_AS(compute_raw_features(db, db.frames, out), std::out_of_range);
  CHECK_THROWS_AS(db.clip_of(-1), std::out_of_range);
}
