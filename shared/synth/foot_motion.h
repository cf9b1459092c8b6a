#pragma once
// Foot targets per frame from the footstep plan: planted (with heel-strike and toe-off rolls about
// the heel and the toe) or swinging between footholds with ground clearance.
#include <array>
#include <vector>

#include "shared/synth/gait_plan.h"

namespace mmrl::synth {

struct FootPose {
  V3 ankle = V3::Zero();
  Q rotation = Q::Identity();  // foot world rotation (yaw, then pitch about the foot's X)
  double toe_bend = 0.0;       // ToeBase pitch relative to the foot (keeps toes flat at push-off)
  double heading = 0.0;        // foot yaw without toe-out (for the knee direction)
  bool planted = false;
};

std::vector<std::array<FootPose, 2>> foot_motion(const GaitPlan& plan, double fps, int frames);

}  // namespace mmrl::synth
