// The motion-quality meter on hand-built frame sequences whose answers are known by construction:
// each case breaks if the meter's rule for that figure changes.
#include <catch2/catch.hpp>

#include <cmath>

#include "quality_fixture.h"

using namespace mmrl;
using namespace mmrl::test;

namespace {
constexpr float kFps = 60.0f;
}

TEST_CASE("foot skate: a planted foot sliding at 0.6 m/s reads 0.6 m/s, a still planted foot 0", "[quality][skate]") {
  const Database db = labelled_db();
  QualityMeter meter(db);
  Pose pose;
  for (int k = 0; k <= 60; ++k) {
    pose.local[kLeftAnkle].x() = 0.1f + 0.01f * k;  // 0.01 m per frame = 0.6 m/s, ankle and toe together
    pose.local[kLeftToe].x() = 0.1f + 0.01f * k;
    meter.add(pose.played(k));
  }
  const MotionQuality q = meter.report();
  CHECK(q.frames == 61);
  CHECK(q.foot_skate.samples == 120);  // both feet, 60 differenced frames
  CHECK(q.foot_skate_left_mean == Approx(0.6).epsilon(1e-3));
  CHECK(q.foot_skate_right_mean == Approx(0.0).margin(1e-6));
  CHECK(q.foot_skate.mean == Approx(0.3).epsilon(1e-3));
  CHECK(q.foot_skate.max == Approx(0.6).epsilon(1e-3));
  CHECK(q.frozen_frames == 0);  // the root stands: no glide
}

TEST_CASE("foot skate: the slower of ankle and toe counts, and only while the label says planted", "[quality][skate]") {
  Database db = labelled_db();
  SECTION("a heel lifting over a planted toe is no skate") {
    QualityMeter meter(db);
    Pose pose;
    for (int k = 0; k <= 30; ++k) {
      pose.local[kLeftAnkle].z() = -0.01f * k;  // the ankle swings, the toe stays
      meter.add(pose.played(k));
    }
    CHECK(meter.report().foot_skate_left_mean == Approx(0.0).margin(1e-6));
  }
  SECTION("a foot in swing (not planted) moving fast is not measured") {
    for (int f = 0; f < db.frames; ++f) db.contacts[f][0] = 0;
    QualityMeter meter(db);
    Pose pose;
    for (int k = 0; k <= 30; ++k) {
      pose.local[kLeftAnkle].x() = pose.local[kLeftToe].x() = 0.1f + 0.05f * k;  // 3 m/s
      meter.add(pose.played(k));
    }
    const MotionQuality q = meter.report();
    CHECK(q.foot_skate.samples == 30);  // the right foot only
    CHECK(q.foot_skate.max == Approx(0.0).margin(1e-6));
  }
}

TEST_CASE("foot skate is measured in the world: a foot fixed on the ground under a walking root does not skate",
          "[quality][skate]") {
  const Database db = labelled_db();
  QualityMeter meter(db);
  Pose pose;
  const Vec3 left_ankle_world(0.1f, 0.08f, 0.0f), left_toe_world(0.1f, 0.02f, 0.15f);
  for (int k = 0; k <= 30; ++k) {
    pose.root = Vec3(0.0f, 0.0f, k / kFps);  // 1 m/s forward
    pose.local[kLeftAnkle] = left_ankle_world - pose.root;  // planted where it is
    pose.local[kLeftToe] = left_toe_world - pose.root;
    meter.add(pose.played(k));  // the right foot is carried with the root: it slides at 1 m/s
  }
  const MotionQuality q = meter.report();
  CHECK(q.foot_skate_left_mean == Approx(0.0).margin(1e-5));
  CHECK(q.foot_skate_right_mean == Approx(1.0).epsilon(1e-3));
  CHECK(q.root_speed.mean == Approx(1.0).epsilon(1e-3));
  CHECK(q.frozen_frames == 0);  // the left foot moves in the root's frame: the pose is not still
}

TEST_CASE("held frames: the same database frame on consecutive played frames, no transition", "[quality][held]") {
  const Database db = labelled_db();
  QualityMeter meter(db);
  Pose pose;
  for (int frame : {10, 11, 11, 11, 12, 13}) meter.add(pose.played(frame));
  const MotionQuality q = meter.report();
  CHECK(q.held_frames == 2);
  CHECK(q.held_ratio == Approx(2.0 / 5.0));
  CHECK(q.transitions == 0);
}

TEST_CASE("frozen glide: a still pose on a root faster than 0.3 m/s, standing still or walking is none",
          "[quality][glide]") {
  const Database db = labelled_db();
  const auto run = [&](float root_speed, float hip_speed) {
    QualityMeter meter(db);
    Pose pose;
    for (int k = 0; k <= 30; ++k) {
      pose.root = Vec3(0.0f, 0.0f, root_speed * k / kFps);
      pose.local[kHips].x() = hip_speed * k / kFps;  // the hips move in the root's frame
      meter.add(pose.played(k));
    }
    return meter.report();
  };
  const MotionQuality glide = run(1.2f, 0.0f);
  CHECK(glide.frozen_frames == 30);
  CHECK(glide.frozen_ratio == Approx(1.0));
  CHECK(glide.foot_skate.mean == Approx(1.2).epsilon(1e-3));  // its feet slide with the root
  CHECK(run(0.25f, 0.0f).frozen_frames == 0);   // slower than glide_root_speed: standing, drifting
  CHECK(run(1.2f, 0.5f).frozen_frames == 0);   // hips moving at 0.5 m/s: a pose that moves
  CHECK(run(1.2f, 0.05f).frozen_frames == 30); // 0.05 m/s is below still_pose_speed: still
}

TEST_CASE("transitions: a frame not next in its clip, pose jump is the largest joint move, a rewind goes back",
          "[quality][transitions]") {
  const Database db = labelled_db(200, 100);
  QualityMeter meter(db);
  Pose pose;
  for (int frame : {10, 11, 12}) meter.add(pose.played(frame));
  pose.local[kRightToe].z() += 0.2f;  // the transition moves one joint 0.2 m
  meter.add(pose.played(150));        // another clip
  meter.add(pose.played(151));
  meter.add(pose.played(99));         // back to clip 0: a transition, not a rewind (another clip)
  meter.add(pose.played(100));        // next frame number, but the next clip: a transition
  meter.add(pose.played(101));
  meter.add(pose.played(130));        // forward in the clip: a transition
  meter.add(pose.played(131));
  meter.add(pose.played(120));        // 11 frames back in the same clip: a rewind
  const MotionQuality q = meter.report();
  CHECK(q.transitions == 5);
  CHECK(q.rewinds == 1);
  CHECK(q.pose_jump.samples == 5);
  CHECK(q.pose_jump.max == Approx(0.2f).epsilon(1e-4));
  CHECK(q.transitions_per_second == Approx(5 * kFps / 10.0));
}

TEST_CASE("root kinematics: constant velocity has no acceleration, a steady turn reads its yaw rate",
          "[quality][root]") {
  const Database db = labelled_db();
  QualityMeter meter(db);
  Pose pose;
  for (int k = 0; k <= 120; ++k) {
    pose.root = Vec3(1.5f * k / kFps, 0.0f, 0.0f);
    pose.yaw = 3.0f + 1.0f * k / kFps;  // 1 rad/s, crossing pi (the wrap must not read as a spin)
    meter.add(pose.played(k % 100));
  }
  const MotionQuality q = meter.report();
  CHECK(q.root_speed.mean == Approx(1.5).epsilon(1e-3));
  CHECK(q.root_acceleration.max == Approx(0.0).margin(0.05));
  CHECK(q.yaw_rate.mean == Approx(1.0).epsilon(2e-3));
  CHECK(q.yaw_rate.max == Approx(1.0).epsilon(5e-3));
}

TEST_CASE("hip band: hips below every database frame's count as outside", "[quality][hips]") {
  const Database db = labelled_db();  // hips 0.8 .. 1.0 m
  QualityMeter meter(db);
  Pose pose;
  for (int k = 0; k < 10; ++k) meter.add(pose.played(k));
  pose.local[kHips].y() = 0.68f;  // the glide's lunge
  for (int k = 10; k < 20; ++k) meter.add(pose.played(k));
  const MotionQuality q = meter.report();
  CHECK(q.hip_band_min == Approx(0.8f));
  CHECK(q.hip_band_max == Approx(1.0f));
  CHECK(q.hip_outside_ratio == Approx(0.5));
}

TEST_CASE("begin_sequence: nothing is differenced across a reset", "[quality]") {
  const Database db = labelled_db();
  QualityMeter meter(db);
  Pose pose;
  for (int k = 0; k < 5; ++k) meter.add(pose.played(k));
  meter.begin_sequence();
  pose.root = Vec3(50.0f, 0.0f, 0.0f);  // a new episode elsewhere
  for (int k = 60; k < 65; ++k) meter.add(pose.played(k));
  const MotionQuality q = meter.report();
  CHECK(q.frames == 10);
  CHECK(q.root_speed.samples == 8);
  CHECK(q.root_speed.max == Approx(0.0).margin(1e-6));
  CHECK(q.transitions == 0);
  CHECK(q.foot_skate.max == Approx(0.0).margin(1e-6));
}
