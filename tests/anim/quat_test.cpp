#include <catch2/catch.hpp>

#include "shared/anim/quat.h"

using namespace mmrl;

namespace {
float angle_between(const Quat& a, const Quat& b) { return a.angularDistance(b); }
}  // namespace

TEST_CASE("quat_exp inverts quat_log for rotations up to almost a full turn", "[anim][quat]") {
  for (float angle : {0.0f, 1e-5f, 0.3f, 1.5f, 3.0f}) {
    Quat q = quat_from_angle_axis(angle, Vec3(0.3f, -1.0f, 0.5f));
    Quat back = quat_exp(quat_log(q));
    CHECK(angle_between(q, back) < 1e-4f);
    Vec3 v = quat_to_scaled_angle_axis(q);
    CHECK(v.norm() == Approx(angle).margin(1e-4));
    CHECK(angle_between(quat_from_scaled_angle_axis(v), q) < 1e-4f);
  }
}

TEST_CASE("quat_slerp hits its endpoints and halves the angle", "[anim][quat]") {
  Quat a = quat_from_angle_axis(0.2f, Vec3::UnitX());
  Quat b = quat_from_angle_axis(1.4f, Vec3(0, 1, 1));
  CHECK(angle_between(quat_slerp(a, b, 0.0f), a) < 1e-5f);
  CHECK(angle_between(quat_slerp(a, b, 1.0f), b) < 1e-5f);
  Quat m = quat_slerp(a, b, 0.5f);
  CHECK(angle_between(a, m) == Approx(angle_between(m, b)).margin(1e-4));
  CHECK(angle_between(a, m) == Approx(0.5f * angle_between(a, b)).margin(1e-4));
  // Opposite-sign b (the same rotation) takes the short way too.
  Quat nb(-b.w(), -b.x(), -b.y(), -b.z());
  CHECK(angle_between(quat_slerp(a, nb, 0.5f), m) < 1e-4f);
}

TEST_CASE("heading_of reads the yaw about +Y with +Z forward", "[anim][quat]") {
  for (float yaw : {-3.0f, -1.2f, 0.0f, 0.7f, 2.5f}) {
    CHECK(heading_of(quat_from_heading(yaw)) == Approx(yaw).margin(1e-5));
    // A pitch/roll on top (applied in the local frame) leaves a small-tilt heading unchanged.
    Quat tilted = quat_from_heading(yaw) * quat_from_angle_axis(0.3f, Vec3::UnitX());
    CHECK(heading_of(tilted) == Approx(yaw).margin(1e-5));
    CHECK(angle_between(quat_heading_only(tilted), quat_from_heading(yaw)) < 1e-5f);
  }
  // +X is the character's left: turning left by 90 degrees faces +X.
  Vec3 f = quat_from_heading(1.5707963f) * Vec3::UnitZ();
  CHECK(f.x() == Approx(1.0f).margin(1e-5));
}

TEST_CASE("angular_velocity recovers a constant spin", "[anim][quat]") {
  Vec3 omega(0.5f, -2.0f, 1.0f);  // rad/s
  float dt = 1.0f / 60.0f;
  Quat a = quat_from_angle_axis(0.4f, Vec3(1, 2, 3));
  Quat b = quat_from_scaled_angle_axis(omega * dt) * a;
  Vec3 w = angular_velocity(a, b, dt);
  CHECK((w - omega).norm() < 1e-2f);
}
