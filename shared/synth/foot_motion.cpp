#include "shared/synth/foot_motion.h"

#include "shared/synth/gait_params.h"
#include "shared/synth/synth_skeleton.h"

namespace mmrl::synth {

namespace {

// Foot rotated by `pitch` (+ = toes down) about a pivot given in the foot's frame relative to the ankle.
FootPose pivoted(const V3& plant, double yaw, double pitch, const V3& pivot_local) {
  const Q yaw_q = rot_y(yaw), rot = yaw_q * rot_x(pitch);
  const V3 ankle_flat = plant + V3(0.0, kAnkleHeight, 0.0);
  const V3 pivot = ankle_flat + yaw_q * pivot_local;
  FootPose p;
  p.ankle = pivot - rot * pivot_local;
  p.rotation = rot;
  return p;
}

// Fraction of the swing after which the foot is over its foothold (the rest is setting it down).
double arrival(const Stance& to) { return lerp(0.93, 0.95, to.g); }

const V3 kHeelLocal(0.0, -kAnkleHeight, -kHeelBack);
const V3 kToeLocal(0.0, -kToeDrop, kToeForward);

FootPose stance_pose(const Stance& s, double t) {
  const double since = t - s.t_on, until = s.t_off - t;
  FootPose p;
  if (until < s.toe_time) {
    // Push-off: heel rises about the ball of the foot, accelerating into the swing.
    const double u = 1.0 - until / s.toe_time;
    const double pitch = s.toe_pitch * u * u;
    p = pivoted(s.plant, s.yaw, pitch, kToeLocal);
    p.toe_bend = -pitch;
  } else if (since < s.heel_time) {
    // Heel strike: toes come down about the heel.
    const double pitch = -s.heel_pitch * (1.0 - smoothstep(since / s.heel_time));
    p = pivoted(s.plant, s.yaw, pitch, kHeelLocal);
  } else {
    p = pivoted(s.plant, s.yaw, 0.0, kHeelLocal);
  }
  p.planted = true;
  return p;
}

FootPose swing_pose(const Stance& from, const Stance& to, double t) {
  const FootPose a = stance_pose(from, from.t_off), b = stance_pose(to, to.t_on);
  const double tau = clamp01((t - from.t_off) / std::max(1e-6, to.t_on - from.t_off));
  // Arrive over the foothold a little early and set down vertically, so landings do not skid.
  const double s = min_jerk(tau / arrival(to));
  FootPose p;
  p.ankle = a.ankle + (b.ankle - a.ankle) * s;
  // Height between the footholds settles a little before the foot is over its target.
  p.ankle.y() = lerp(a.ankle.y(), b.ankle.y(), min_jerk(tau / (arrival(to) - 0.04)));
  // Lift early, land softly: peak at a third of the swing, zero vertical speed at landing.
  const double bump = 6.75 * tau * (1.0 - tau) * (1.0 - tau);
  p.ankle.y() += to.clearance * bump;
  const double yaw = lerp(from.yaw, to.yaw, s);
  const double pitch = lerp(from.toe_pitch, -to.heel_pitch, smoothstep(tau / 0.8));
  p.rotation = rot_y(yaw) * rot_x(pitch);
  p.toe_bend = -from.toe_pitch * (1.0 - smoothstep(tau / 0.35));
  p.planted = false;
  return p;
}

}  // namespace

std::vector<std::array<FootPose, 2>> foot_motion(const GaitPlan& plan, double fps, int frames) {
  std::vector<std::array<FootPose, 2>> out(static_cast<size_t>(frames));
  for (int f = 0; f < 2; ++f) {
    const double side = f == 0 ? 1.0 : -1.0;
    const auto& list = plan.stances[f];
    size_t k = 0;
    for (int i = 0; i < frames; ++i) {
      const double t = i / fps;
      while (k + 1 < list.size() && t >= list[k + 1].t_on) ++k;
      const Stance& s = list[k];
      FootPose p;
      double heading;
      if (t < s.t_off || k + 1 >= list.size()) {
        p = stance_pose(s, std::min(t, s.t_off));
        heading = s.yaw - side * kToeOut;
      } else {
        p = swing_pose(s, list[k + 1], t);
        heading = lerp(s.yaw, list[k + 1].yaw, min_jerk((t - s.t_off) / (arrival(list[k + 1]) * (list[k + 1].t_on - s.t_off)))) - side * kToeOut;
      }
      p.heading = heading;
      out[static_cast<size_t>(i)][static_cast<size_t>(f)] = p;
    }
  }
  return out;
}

}  // namespace mmrl::synth
