#include "shared/synth/gait_plan.h"

#include "shared/synth/gait_params.h"

namespace mmrl::synth {

namespace {

constexpr double kOpen = 1e9;
constexpr double kStillDistance = 0.01;  // m
constexpr double kStillYaw = 2.0 * kDeg;

// Does the root stay within tolerance of `ref` over frames [i, i + window]?
bool still_over(const std::vector<RootFrame>& root, int i, int window, const RootFrame& ref) {
  const int n = static_cast<int>(root.size());
  for (int s = i; s <= std::min(n - 1, i + window); ++s) {
    if ((root[s].pos - ref.pos).norm() > kStillDistance) return false;
    if (std::abs(root[s].yaw - ref.yaw) > kStillYaw) return false;
  }
  return true;
}

// Phase 1: run the clock, stopping it in double support while the root stands still.
void run_clock(const std::vector<RootFrame>& root, double fps, GaitPlan& plan) {
  const int n = static_cast<int>(root.size());
  const double dt = 1.0 / fps;
  const int freeze_window = static_cast<int>(0.9 * fps);    // must stay still this long to stop stepping
  const int unfreeze_window = static_cast<int>(0.35 * fps); // start stepping just before the root moves
  plan.frames.resize(static_cast<size_t>(n));

  // Standing at the start: left planted since phase 0, right since -0.5, clock in double support.
  double phase = 0.05;
  bool frozen = true;
  RootFrame frozen_ref = root[0];
  for (int f = 0; f < 2; ++f) {
    Stance s;
    s.t_on = -kOpen;
    s.t_off = kOpen;
    plan.stances[f].push_back(s);
  }
  std::array<double, 2> step_start{{0.0, -1.0}};  // own phase (phase - offset) at which the current stance began
  std::array<bool, 2> in_stance{{true, true}};

  for (int i = 0; i < n; ++i) {
    const RootFrame& r = root[i];
    const double speed = std::sqrt(r.vel.x() * r.vel.x() + r.vel.z() * r.vel.z());
    const double g = run_factor(speed);
    if (frozen) {
      if (!still_over(root, i, unfreeze_window, frozen_ref)) frozen = false;
    } else if (in_stance[0] && in_stance[1] && speed < 0.05 && still_over(root, i, freeze_window, r)) {
      frozen = true;
      frozen_ref = r;
    }
    const double prev = phase;
    if (!frozen && i > 0) phase += 0.5 * cadence(speed, g) * dt;

    for (int f = 0; f < 2; ++f) {
      const double offset = f == 0 ? 0.0 : 0.5;
      Stance& cur = plan.stances[f].back();
      auto time_at = [&](double target) {  // sub-frame time where the foot's phase reaches target
        const double a = (target - (prev - offset)) / std::max(1e-12, phase - prev);
        return (i - 1 + std::max(0.0, std::min(1.0, a))) * dt;
      };
      if (in_stance[f] && phase - offset >= step_start[f] + cur.duty) {
        cur.t_off = time_at(step_start[f] + cur.duty);
        in_stance[f] = false;
      }
      const double next = step_start[f] + 1.0;
      if (!in_stance[f] && phase - offset >= next) {
        Stance s;
        s.t_on = time_at(next);
        s.t_off = kOpen;
        s.speed = speed;
        s.g = g;
        s.duty = duty_factor(speed, g);
        s.cadence = cadence(speed, g);
        plan.stances[f].push_back(s);
        step_start[f] = next;
        in_stance[f] = true;
      }
      if (frozen && in_stance[f] && plan.stances[f].back().frozen_frame < 0) plan.stances[f].back().frozen_frame = i;
    }
    plan.frames[static_cast<size_t>(i)] = {phase, frozen, speed, g, duty_factor(speed, g)};
  }
}

// Phase 2: where each stance plants its foot, and how the foot rolls.
void place_feet(const std::vector<RootFrame>& root, double fps, GaitPlan& plan) {
  const double end_time = (static_cast<double>(root.size()) - 1.0) / fps;
  for (int f = 0; f < 2; ++f) {
    const double side = f == 0 ? 1.0 : -1.0;  // left is +X
    auto& list = plan.stances[f];
    for (Stance& s : list) {
      if (s.frozen_frame >= 0) {
        // Standing: feet side by side under the pose the character stands in.
        const RootFrame& r = root[static_cast<size_t>(s.frozen_frame)];
        s.plant = r.pos + side * kIdleHalfWidth * left_of(r.yaw);
        s.yaw = r.yaw + side * kToeOut;
        continue;
      }
      const double t0 = std::max(0.0, std::min(end_time, s.t_on));
      const double t1 = std::max(0.0, std::min(end_time, s.t_off));
      const RootFrame a = sample_root(root, t0 * fps), b = sample_root(root, t1 * fps);
      const RootFrame m = sample_root(root, 0.5 * (t0 + t1) * fps);
      // The hip passes over the foot around mid-stance; shifting the foothold back a little balances
      // the reach needed at heel strike (heel ahead) and at toe-off (heel up, behind).
      const V3 travel = b.pos - a.pos;
      // Side-stepping widens the base so the feet never cross.
      const double lateral = std::abs(m.vel.dot(left_of(m.yaw)));
      const double half_width = step_half_width(s.g) + 0.5 * lateral / s.cadence;
      s.plant = m.pos - lerp(0.08, 0.2, s.g) * travel + side * half_width * left_of(m.yaw);
      s.yaw = m.yaw + side * kToeOut;
    }
    // Rolls and lift depend on the stride into and out of each foothold.
    for (size_t k = 0; k < list.size(); ++k) {
      Stance& s = list[k];
      const double heading = s.yaw - side * kToeOut;
      auto stride_gain = [&](const Stance& from, const Stance& to) {
        const V3 d = to.plant - from.plant;
        const double len = d.norm();
        if (len < 0.05) return 0.0;
        const double forwardness = clamp01(d.dot(forward_of(heading)) / len);
        return forwardness * clamp01(len / 0.6);
      };
      const double in_gain = k > 0 ? stride_gain(list[k - 1], s) : 0.0;
      const double out_gain = k + 1 < list.size() ? stride_gain(s, list[k + 1]) : 0.0;
      const double v = s.speed;
      s.heel_pitch = in_gain * lerp(10.0 + 5.0 * clamp01(v - 0.8), 2.0, s.g) * kDeg;
      s.toe_pitch = out_gain * lerp(26.0 + 12.0 * clamp01(v - 0.8), 36.0, s.g) * kDeg;
      const double nominal = 2.0 * s.duty / s.cadence;
      s.heel_time = 0.15 * nominal;
      s.toe_time = lerp(0.40, 0.55, s.g) * nominal;
      const double in_len = k > 0 ? (s.plant - list[k - 1].plant).norm() : 0.0;
      s.clearance = swing_clearance(v, s.g) * std::max(0.6, clamp01(in_len / 0.5));  // even small steps lift
    }
  }
}

}  // namespace

GaitPlan plan_gait(const std::vector<RootFrame>& root, double fps) {
  GaitPlan plan;
  if (root.empty()) return plan;
  run_clock(root, fps, plan);
  place_feet(root, fps, plan);
  return plan;
}

}  // namespace mmrl::synth
