#pragma once
// Footstep planning from a root path: a gait clock (phase, cycles) that stops in double support
// when the character stands still, stance intervals per foot, and where each foot is planted.
#include <array>
#include <vector>

#include "shared/synth/root_path.h"

namespace mmrl::synth {

struct GaitFrame {
  double phase = 0.0;  // cycles, unwrapped; left heel strike at integers, right at +0.5
  bool frozen = false; // standing: clock stopped in double support
  double speed = 0.0;
  double g = 0.0;      // run factor
  double duty = 0.6;
};

struct Stance {
  double t_on = 0.0, t_off = 0.0;  // seconds; +-1e9 when open-ended
  double duty = 0.6, cadence = 1.6, g = 0.0, speed = 0.0;
  int frozen_frame = -1;           // first standing frame inside this stance, -1 if none
  // Filled by plan_gait once the intervals are known:
  V3 plant = V3::Zero();           // ground point under the ankle when the foot is flat
  double yaw = 0.0;                // foot yaw (includes toe-out)
  double heel_pitch = 0.0;         // toe-up at heel strike, rad
  double toe_pitch = 0.0;          // heel-up at toe-off, rad
  double heel_time = 0.0, toe_time = 0.0;  // durations of the heel roll and the toe roll, s
  double clearance = 0.1;          // lift of the swing that lands on this stance
};

struct GaitPlan {
  std::vector<GaitFrame> frames;
  std::array<std::vector<Stance>, 2> stances;  // [0] left, [1] right, in time order
};

GaitPlan plan_gait(const std::vector<RootFrame>& root, double fps);

}  // namespace mmrl::synth
