#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "pose_fixture.h"
#include "shared/db/database_pose.h"
#include "shared/pose/display_pose.h"
#include "shared/pose/skinning.h"

using namespace mmrl;
using mmrl::test::pose_db;

namespace {

// The first frame with both feet planted, -1 if none.
int both_feet_down(const Database& db) {
  for (int k = 0; k < db.frames; ++k)
    if (db.contacts[k][0] && db.contacts[k][1]) return k;
  return -1;
}

// The first frame with both feet down, its global pose, and that pose with the whole body moved `metres`
// forward: the animation's body drifting over a planted foot, as after a transition that lands later in a stance.
struct DriftingStance {
  int frame = -1;
  std::vector<Vec3> P0;
  std::vector<Quat> R0;
  Vec3 forward = Vec3::UnitZ();
  explicit DriftingStance(const Database& db) : frame(both_feet_down(db)), P0(db.joints()), R0(db.joints()) {
    if (frame < 0) return;
    database_global_pose(db, frame, false, P0.data(), R0.data());
    forward = R0[0] * Vec3::UnitZ();
  }
  void moved(float metres, std::vector<Vec3>& P, std::vector<Quat>& R) const {
    for (size_t j = 0; j < P0.size(); ++j) P[j] = P0[j] + forward * metres, R[j] = R0[j];
  }
};

}  // namespace

TEST_CASE("foot lock: planted feet stay put, skate drops, the legs keep their lengths", "[pose][footlock]") {
  const Database& db = pose_db();
  DisplayPose shown(db);
  int locked_frames = 0, held = 0;
  double worst_stretch = 0;
  Vec3 lock[2];
  bool was_locked[2] = {false, false};
  test::baseline_walk(60.0f, 5, [&](const Matcher& m, float dt) {
    shown.update(m, dt);
    const auto& P = shown.positions();
    for (int j = 1; j < db.joints(); ++j) {
      const int p = db.skeleton.parents[j];
      const double a = (P[j] - P[p]).norm(), b = (m.world_positions()[j] - m.world_positions()[p]).norm();
      worst_stretch = std::max(worst_stretch, std::abs(a - b));
    }
    for (int s = 0; s < 2; ++s) {
      const bool on = shown.lock().locked(s);
      if (on && was_locked[s]) {
        ++locked_frames;
        // The lock point is where the foot touched down, and the planted point is there.
        CHECK(shown.lock().lock_point(s).isApprox(lock[s]));
        if ((P[shown.lock().planted_joint(s)] - lock[s]).norm() < 0.01f) ++held;
      }
      if (on) lock[s] = shown.lock().lock_point(s);
      was_locked[s] = on;
    }
  });
  const double played = shown.skate_played().mean_cm_per_frame(), after = shown.skate_shown().mean_cm_per_frame();
  INFO("foot skate " << played << " -> " << after << " cm/frame over " << shown.skate_shown().samples()
                     << " foot-frames; " << held << " of " << locked_frames << " locked frames within 1 cm");
  CHECK(locked_frames > 1000);
  CHECK(held >= 0.95 * locked_frames);
  CHECK(after < 0.5 * played);
  CHECK(worst_stretch < 1e-4);
}

TEST_CASE("foot lock off: the pose shown is the animation", "[pose][footlock]") {
  const Database& db = pose_db();
  DisplayPose shown(db);
  shown.set_foot_lock(false);
  double worst = 0;
  test::baseline_walk(10.0f, 6, [&](const Matcher& m, float dt) {
    shown.update(m, dt);
    for (int j = 0; j < db.joints(); ++j) worst = std::max<double>(worst, (shown.positions()[j] - m.world_positions()[j]).norm());
  });
  CHECK(worst == 0.0);
  CHECK(shown.skate_shown().mean_speed() == shown.skate_played().mean_speed());
}

TEST_CASE("foot lock: after a contact the foot eases back onto the animation", "[pose][footlock]") {
  const Database& db = pose_db();
  DisplayPose shown(db);
  double worst_free = 0;  // feet off the ground for 0.5 s or more
  int free_frames[2] = {0, 0};
  test::baseline_walk(30.0f, 7, [&](const Matcher& m, float dt) {
    shown.update(m, dt);
    for (int s = 0; s < 2; ++s) {
      free_frames[s] = db.contacts[m.frame()][s] ? 0 : free_frames[s] + 1;
      const int j = shown.lock().planted_joint(s);
      if (free_frames[s] >= 30) worst_free = std::max<double>(worst_free, (shown.positions()[j] - m.world_positions()[j]).norm());
    }
  });
  CHECK(worst_free < 0.01);
}

TEST_CASE("skinning: the rest pose maps to itself, a posed skeleton moves every rest joint onto its pose", "[pose][skin]") {
  const Database& db = pose_db();
  const std::vector<Vec3> rest = rest_positions(db.skeleton);
  const int J = db.joints();
  std::vector<Quat> I(J, Quat::Identity());
  std::vector<float> m(J * kSkinFloats);
  skin_matrices(rest, rest.data(), I.data(), m.data());
  for (int j = 0; j < J; ++j)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) CHECK(m[j * 12 + 4 * r + c] == Approx(r == c ? 1.0f : 0.0f).margin(1e-6));
  std::vector<Vec3> P(J);
  std::vector<Quat> R(J);
  database_global_pose(db, 500, false, P.data(), R.data());
  skin_matrices(rest, P.data(), R.data(), m.data());
  for (int j = 0; j < J; ++j) {
    const float* a = &m[j * 12];
    for (int r = 0; r < 3; ++r) {
      const float v = a[4 * r] * rest[j].x() + a[4 * r + 1] * rest[j].y() + a[4 * r + 2] * rest[j].z() + a[4 * r + 3];
      CHECK(v == Approx(P[j][r]).margin(1e-5));
    }
    // A point along the bone to a child lands along the posed bone.
    for (int k = j + 1; k < J; ++k)
      if (j > 0 && db.skeleton.parents[k] == j) {  // (the hips move off their offset: not joint 0's bone)
        const Vec3 mid = 0.5f * (rest[j] + rest[k]);
        Vec3 out;
        for (int r = 0; r < 3; ++r) out[r] = a[4 * r] * mid.x() + a[4 * r + 1] * mid.y() + a[4 * r + 2] * mid.z() + a[4 * r + 3];
        CHECK((out - 0.5f * (P[j] + P[k])).norm() < 1e-4f);
      }
  }
}

// The body drifts forward over the planted foot (DriftingStance): the held toe ends up behind what the straight
// leg reaches.
TEST_CASE("foot lock: a toe held behind the leg's reach stays on its lock, the heel lifting at most toe_pivot_max",
          "[pose][footlock]") {
  const Database& db = pose_db();
  const int J = db.joints(), toe = db.roles.left_toe;
  REQUIRE(toe >= 0);
  const DriftingStance stance(db);  // the foot is under the body
  const int f = stance.frame;
  REQUIRE(f >= 0);
  const std::vector<Vec3>& P0 = stance.P0;
  const std::vector<Quat>& R0 = stance.R0;
  const Vec3 forward = stance.forward;
  std::vector<Vec3> P(J);
  std::vector<Quat> R(J);
  FootLockConfig config;
  FootLock lock(db, config);
  const float dt = 1.0f / db.fps;
  double worst_off = 0, worst_turn = 0, worst_stretch = 0;
  int frames = 0;
  // 35 cm over 0.6 s: within the unlock radius, beyond the straight leg's reach.
  for (int k = 0; k <= 35; ++k, ++frames) {
    stance.moved(0.01f * k, P, R);
    lock.apply(f, dt, P.data(), R.data());
    REQUIRE(lock.locked(0));
    worst_off = std::max<double>(worst_off, (P[toe] - lock.lock_point(0)).norm());
    worst_turn = std::max<double>(worst_turn, R[db.roles.left_foot].angularDistance(R0[db.roles.left_foot]));
    for (int j = 1; j < J; ++j) {
      const int p = db.skeleton.parents[j];
      worst_stretch = std::max<double>(worst_stretch, std::abs((P[j] - P[p]).norm() - (P0[j] - P0[p]).norm()));
    }
  }
  // How far the straight leg falls short: the ankle the toe's lock needs without turning the foot.
  const Vec3 need = lock.lock_point(0) + (P0[db.roles.left_foot] - P0[toe]) - (P0[db.roles.left_upper_leg] + forward * 0.35f);
  const float leg = (P0[db.roles.left_knee] - P0[db.roles.left_upper_leg]).norm() + (P0[db.roles.left_foot] - P0[db.roles.left_knee]).norm();
  INFO("ankle needed " << need.norm() << " m from the hip, leg " << leg << " m; toe off its lock by at most " << worst_off
                       << " m, foot turned by at most " << worst_turn << " rad");
  REQUIRE(need.norm() > leg);  // the case is one the straight leg cannot reach
  CHECK(worst_off < 0.002);
  CHECK(worst_turn <= config.toe_pivot_max + 1e-3);
  CHECK(worst_turn > 0.05);
  CHECK(worst_stretch < 1e-4);
}

TEST_CASE("foot lock: toe_pivot_max bounds the turn, a lock out of reach even then lets the toe go", "[pose][footlock]") {
  const Database& db = pose_db();
  const int J = db.joints(), toe = db.roles.left_toe;
  const DriftingStance stance(db);  // the foot is under the body
  const int f = stance.frame;
  REQUIRE(f >= 0);
  std::vector<Vec3> P(J);
  std::vector<Quat> R(J);
  FootLockConfig config;
  config.toe_pivot_max = 0.2f;
  FootLock lock(db, config);
  double worst_turn = 0, last_off = 0;
  for (int k = 0; k <= 35; ++k) {
    stance.moved(0.01f * k, P, R);
    lock.apply(f, 1.0f / db.fps, P.data(), R.data());
    worst_turn = std::max<double>(worst_turn, R[db.roles.left_foot].angularDistance(stance.R0[db.roles.left_foot]));
    last_off = (P[toe] - lock.lock_point(0)).norm();
  }
  INFO("turn " << worst_turn << " rad, toe off its lock " << last_off << " m");
  CHECK(worst_turn <= 0.2 + 1e-3);
  CHECK(last_off > 0.005);
  CHECK_THROWS_AS(FootLock(db, FootLockConfig{0.4f, 0.1f, -1.0f}), std::invalid_argument);
}
