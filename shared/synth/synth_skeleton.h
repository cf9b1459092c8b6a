#pragma once
// Joint indices and proportions of the synthesized character (adult, ~1.75 m).
#include "shared/anim/skeleton.h"

namespace mmrl::synth {

enum Joint {
  kHips, kSpine, kSpine1, kSpine2, kNeck, kHead,
  kLeftShoulder, kLeftArm, kLeftForeArm, kLeftHand,
  kRightShoulder, kRightArm, kRightForeArm, kRightHand,
  kLeftUpLeg, kLeftLeg, kLeftFoot, kLeftToeBase,
  kRightUpLeg, kRightLeg, kRightFoot, kRightToeBase,
  kJointCount
};

// Leg geometry the planner and IK rely on (metres).
constexpr double kHipsRestHeight = 1.00;
constexpr double kHipHalfWidth = 0.09;   // hip joint x offset from Hips
constexpr double kHipDrop = 0.05;        // hip joint below Hips
constexpr double kThigh = 0.44;
constexpr double kShin = 0.43;
constexpr double kAnkleHeight = kHipsRestHeight - kHipDrop - kThigh - kShin;  // 0.08
constexpr double kToeForward = 0.13;     // toe joint ahead of the ankle
constexpr double kToeDrop = 0.06;        // toe joint below the ankle
constexpr double kHeelBack = 0.05;       // heel contact point behind the ankle

}  // namespace mmrl::synth
