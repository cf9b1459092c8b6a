#pragma once
// The full-body pose per frame: pelvis (bob, sway, twist, list), leaning torso, stabilized head,
// swinging arms, and legs solved with two-bone IK to the foot targets.
#include <array>
#include <vector>

#include "shared/synth/foot_motion.h"
#include "shared/synth/synth_skeleton.h"

namespace mmrl::synth {

struct IdleStyle {  // per-clip variety in the standing motion
  double sway_period = 5.0, sway_phase = 0.0, look_phase = 0.0, breath_period = 4.0;
};

struct BodyFrames {
  std::vector<V3> hips;   // Hips world position per frame, metres
  std::vector<Q> local;   // frames * kJointCount local rotations (Hips: world)
};

BodyFrames body_pose(const std::vector<RootFrame>& root, const GaitPlan& plan,
                     const std::vector<std::array<FootPose, 2>>& feet, double fps, const IdleStyle& style);

}  // namespace mmrl::synth
