#include "shared/synth/body_pose.h"

#include "shared/synth/gait_params.h"
#include "shared/synth/two_bone_ik.h"

namespace mmrl::synth {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
// Knees never lock straight: the pelvis drops where a leg would have to be longer than this.
constexpr double kMaxReach = 0.995 * (kThigh + kShin);

struct Pelvis {
  V3 pos;
  Q rot;
  double yaw, twist, lean_pitch, lean_roll, list, activity;
};

V3 hip_joint(const Pelvis& p, int side) { return p.pos + p.rot * V3(side == 0 ? kHipHalfWidth : -kHipHalfWidth, -kHipDrop, 0.0); }

// How far the pelvis must drop so a hip joint reaches its ankle target.
double drop_needed(const V3& hip, const V3& ankle) {
  const V3 d = hip - ankle;
  if (d.norm() <= kMaxReach) return 0.0;
  const double horizontal2 = d.x() * d.x() + d.z() * d.z();
  return d.y() - std::sqrt(std::max(0.0, kMaxReach * kMaxReach - horizontal2));
}

// Max filter then box blur of the same radius: smooth and never below the input.
std::vector<double> smooth_upper_bound(const std::vector<double>& x, int radius) {
  const int n = static_cast<int>(x.size());
  std::vector<double> m(x.size()), out(x.size());
  for (int i = 0; i < n; ++i) {
    double v = 0.0;
    for (int k = std::max(0, i - radius); k <= std::min(n - 1, i + radius); ++k) v = std::max(v, x[k]);
    m[i] = v;
  }
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    int c = 0;
    for (int k = i - radius; k <= i + radius; ++k) {
      s += m[std::max(0, std::min(n - 1, k))];
      ++c;
    }
    out[i] = s / c;
  }
  return out;
}

}  // namespace

BodyFrames body_pose(const std::vector<RootFrame>& root, const GaitPlan& plan,
                     const std::vector<std::array<FootPose, 2>>& feet, double fps, const IdleStyle& style) {
  const int n = static_cast<int>(root.size());
  const double dt = 1.0 / fps;
  std::vector<Pelvis> pelvis(static_cast<size_t>(n));
  std::vector<double> drop(static_cast<size_t>(n), 0.0);

  // Smoothed activity (0 standing .. 1 moving) and leans, so oscillations fade in and out.
  double activity = 0.0, lean_pitch = 0.0, lean_roll = 0.0;
  const double k_act = 1.0 - std::exp(-dt / 0.25), k_lean = 1.0 - std::exp(-dt / 0.12);
  for (int i = 0; i < n; ++i) {
    const RootFrame& r = root[i];
    const GaitFrame& gf = plan.frames[i];
    const double t = i * dt, v = gf.speed, g = gf.g, phi = gf.phase;
    const double target_act = gf.frozen ? 0.0 : std::max(0.35, clamp01(v / 0.7));
    activity += (target_act - activity) * (i == 0 ? 1.0 : k_act);
    const double a = activity;

    const double a_fwd = r.acc.dot(forward_of(r.yaw)), a_lat = r.acc.dot(left_of(r.yaw));
    const double pitch_goal = std::max(-10.0, std::min(10.0, 2.5 * a_fwd)) * kDeg + a * lerp(2.0, 8.0, g) * kDeg;
    const double roll_goal = -std::max(-15.0, std::min(15.0, 2.5 * a_lat)) * kDeg;
    lean_pitch += (pitch_goal - lean_pitch) * (i == 0 ? 1.0 : k_lean);
    lean_roll += (roll_goal - lean_roll) * (i == 0 ? 1.0 : k_lean);

    Pelvis& p = pelvis[i];
    p.activity = a;
    p.lean_pitch = lean_pitch;
    p.lean_roll = lean_roll;
    p.yaw = r.yaw;
    // Left leg forward at phase 0: left hip leads (negative yaw); the swing side drops in single support.
    p.twist = -a * lerp(4.0 + 3.0 * std::min(v, 1.8) / 1.8, 7.0, g) * kDeg * std::cos(kTwoPi * phi);
    const double idle_w = std::sin(kTwoPi * t / style.sway_period + style.sway_phase);
    p.list = a * (1.0 - g) * 4.0 * kDeg * std::sin(kTwoPi * phi) + (1.0 - a) * 1.5 * kDeg * idle_w;
    const double tilt = 4.0 * kDeg + 0.3 * lean_pitch;
    p.rot = rot_y(r.yaw + p.twist) * rot_x(tilt) * rot_z(p.list + 0.4 * lean_roll);

    // Sway over the stance foot; bob: walk highest at mid-stance (the reach limit below adds the
    // low point in double support), run lowest at mid-stance and highest in flight.
    const double sway = a * lerp(0.03 - 0.008 * std::min(v, 2.0), 0.008, g) * std::sin(kTwoPi * (phi - 0.05)) -
                        (1.0 - a) * 0.025 * idle_w;
    const double breath = std::sin(kTwoPi * t / style.breath_period);
    const double h_walk = 1.0 - 0.012 * std::min(v, 2.0) + 0.012 * std::cos(2.0 * kTwoPi * (phi - 0.3));
    const double h_run = 0.965 - 0.035 * std::cos(2.0 * kTwoPi * (phi - 0.5 * gf.duty));
    const double h_idle = 0.993 + 0.002 * breath - 0.006 * std::abs(idle_w);
    const double h = lerp(h_idle, lerp(h_walk, h_run, g), a);
    p.pos = r.pos + left_of(r.yaw) * sway + V3(0.0, h, 0.0);
    for (int side = 0; side < 2; ++side) drop[i] = std::max(drop[i], drop_needed(hip_joint(p, side), feet[i][side].ankle));
  }
  const std::vector<double> lowered = smooth_upper_bound(drop, static_cast<int>(0.07 * fps));

  BodyFrames out;
  out.hips.resize(static_cast<size_t>(n));
  out.local.assign(static_cast<size_t>(n) * kJointCount, Q::Identity());
  for (int i = 0; i < n; ++i) {
    Pelvis& p = pelvis[i];
    p.pos.y() -= lowered[i];
    const GaitFrame& gf = plan.frames[i];
    const double t = i * dt, v = gf.speed, g = gf.g, phi = gf.phase, a = p.activity;
    Q* L = &out.local[static_cast<size_t>(i) * kJointCount];
    out.hips[i] = p.pos;
    L[kHips] = p.rot;

    // Torso: counter-rotates the pelvis twist, undoes the list, leans into acceleration and turns.
    const double breath = std::sin(kTwoPi * t / style.breath_period);
    const double thorax_twist = a * lerp(3.0, 6.0, g) * kDeg * std::cos(kTwoPi * phi);
    const double spine_pitch = 0.7 * p.lean_pitch - 4.0 * kDeg;
    const double spine_yaw = thorax_twist - p.twist;
    const double spine_roll = -p.list + 0.6 * p.lean_roll;
    const Q spine = rot_y(spine_yaw / 3.0) * rot_x(spine_pitch / 3.0) * rot_z(spine_roll / 3.0);
    L[kSpine] = spine;
    L[kSpine1] = spine;
    L[kSpine2] = spine * rot_x(-1.2 * kDeg * breath);
    const Q chest = p.rot * L[kSpine] * L[kSpine1] * L[kSpine2];

    // Head: keeps the horizon, looks a little into turns; looks around when standing.
    const double look = std::max(-35.0 * kDeg, std::min(35.0 * kDeg, 0.3 * root[i].yaw_rate)) +
                        (1.0 - a) * 12.0 * kDeg * std::sin(kTwoPi * t / 7.3 + style.look_phase);
    const Q head_goal = rot_y(root[i].yaw + look) * rot_x(4.0 * kDeg);
    const Q total = (chest.conjugate() * head_goal).normalized();
    L[kNeck] = Q::Identity().slerp(0.5, total);
    L[kHead] = (L[kNeck].conjugate() * total).normalized();

    // Arms swing opposite to the legs (left arm forward when the right leg is, at phase 0.5) and
    // hang with gravity rather than with the leaning chest.
    const double arm_amp = lerp(10.0 + 12.0 * std::min(v, 1.8) / 1.8, 30.0, g) * kDeg;
    const double hang = -0.6 * (4.0 * kDeg + 0.3 * p.lean_pitch + spine_pitch);
    for (int side = 0; side < 2; ++side) {
      const double m = side == 0 ? 1.0 : -1.0;
      const double ph = side == 0 ? phi - 0.5 - 0.04 : phi - 0.04;
      const double c = std::cos(kTwoPi * ph);
      const double swing = -a * arm_amp * c - a * 3.0 * kDeg + hang + (1.0 - a) * 1.0 * kDeg * breath;
      const double elbow = (lerp(15.0, 85.0, g) + a * lerp(12.0, 15.0, g) * std::max(0.0, c)) * kDeg;
      const int shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
      L[shoulder] = rot_z(m * (1.0 * kDeg * breath - 2.0 * kDeg));
      L[shoulder + 1] = rot_x(swing) * rot_z(-m * 80.0 * kDeg);
      L[shoulder + 2] = rot_y(-m * elbow);
      L[shoulder + 3] = rot_z(-m * 5.0 * kDeg) * rot_y(-m * 5.0 * kDeg);
    }

    // Legs: IK from the hip joints to the ankle targets, knees toward where foot and pelvis face.
    const Q hips_world = p.rot;
    for (int side = 0; side < 2; ++side) {
      const FootPose& foot = feet[i][side];
      const V3 pole = (forward_of(foot.heading) + forward_of(p.yaw + p.twist)).normalized();
      Q thigh, shin;
      two_bone_ik(hip_joint(p, side), foot.ankle, pole, kThigh, kShin, thigh, shin);
      const int up = side == 0 ? kLeftUpLeg : kRightUpLeg;
      L[up] = (hips_world.conjugate() * thigh).normalized();
      L[up + 1] = (thigh.conjugate() * shin).normalized();
      L[up + 2] = (shin.conjugate() * foot.rotation).normalized();
      L[up + 3] = rot_x(foot.toe_bend);
    }
  }
  return out;
}

}  // namespace mmrl::synth
