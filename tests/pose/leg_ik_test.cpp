#include <catch2/catch.hpp>

#include <vector>

#include "shared/anim/quat.h"
#include "shared/pose/leg_ik.h"

using namespace mmrl;

namespace {

// pelvis 0 -> hip 1 -> knee 2 -> ankle 3 -> toe 4, the knee a little forward (+Z).
struct Leg {
  std::vector<int> parents{-1, 0, 1, 2, 3};
  std::vector<Vec3> P{Vec3(0, 1.0f, 0), Vec3(0.1f, 0.95f, 0), Vec3(0.1f, 0.52f, 0.06f), Vec3(0.1f, 0.1f, 0), Vec3(0.1f, 0.02f, 0.14f)};
  std::vector<Quat> R = std::vector<Quat>(5, Quat::Identity());
  LegChain chain = make_leg_chain(parents, 1, 2, 3);
};

float len(const std::vector<Vec3>& P, int a, int b) { return (P[a] - P[b]).norm(); }

}  // namespace

TEST_CASE("leg IK: a reachable target is reached, bones keep their lengths and the foot its angle", "[pose][ik]") {
  for (const Vec3& target : {Vec3(0.15f, 0.2f, 0.1f), Vec3(0.05f, 0.3f, -0.1f), Vec3(0.3f, 0.15f, 0.2f), Vec3(0.1f, 0.12f, 0.0f)}) {
    Leg l;
    l.R[3] = quat_from_angle_axis(0.3f, Vec3::UnitX());
    const Quat foot = l.R[3];
    const float thigh = len(l.P, 1, 2), shin = len(l.P, 2, 3), foot_len = len(l.P, 3, 4);
    const Vec3 toe_from_ankle = l.P[4] - l.P[3];
    solve_leg_ik(l.chain, target, Vec3::UnitZ(), l.P.data(), l.R.data());
    CHECK((l.P[3] - target).norm() < 1e-4f);
    CHECK(len(l.P, 1, 2) == Approx(thigh).margin(1e-5));
    CHECK(len(l.P, 2, 3) == Approx(shin).margin(1e-5));
    CHECK(len(l.P, 3, 4) == Approx(foot_len).margin(1e-5));
    CHECK(l.R[3].angularDistance(foot) < 1e-4f);
    CHECK(((l.P[4] - l.P[3]) - toe_from_ankle).norm() < 1e-4f);  // the foot moved without turning
    CHECK(l.P[1].isApprox(Vec3(0.1f, 0.95f, 0)));                 // the hip stays
  }
}

TEST_CASE("leg IK: out of reach, the leg points at the target, nearly straight", "[pose][ik]") {
  Leg l;
  const float reach = len(l.P, 1, 2) + len(l.P, 2, 3);
  const Vec3 target(0.1f, -1.0f, 0.3f);
  solve_leg_ik(l.chain, target, Vec3::UnitZ(), l.P.data(), l.R.data());
  const Vec3 dir = (target - l.P[1]).normalized();
  CHECK((l.P[3] - l.P[1]).normalized().dot(dir) > 0.9999f);
  CHECK((l.P[3] - l.P[1]).norm() == Approx(reach - 0.005f).margin(1e-4));
}

TEST_CASE("leg IK: a straight leg bends the way the character faces", "[pose][ik]") {
  Leg l;
  l.P[2] = Vec3(0.1f, 0.525f, 0.0f);
  l.P[3] = Vec3(0.1f, 0.1f, 0.0f);
  solve_leg_ik(l.chain, Vec3(0.1f, 0.3f, 0.0f), Vec3::UnitZ(), l.P.data(), l.R.data());
  CHECK((l.P[3] - Vec3(0.1f, 0.3f, 0.0f)).norm() < 1e-4f);
  CHECK(l.P[2].z() > 0.1f);  // knee forward
}

TEST_CASE("leg IK: a chain that is not root -> mid -> end is refused", "[pose][ik]") {
  const std::vector<int> parents{-1, 0, 1, 2, 0};
  CHECK_THROWS_AS(make_leg_chain(parents, 1, 4, 3), std::invalid_argument);
  CHECK_THROWS_AS(make_leg_chain(parents, 3, 2, 1), std::invalid_argument);
  CHECK_NOTHROW(make_leg_chain(parents, 1, 2, 3));
}
