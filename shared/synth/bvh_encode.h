#pragma once
// Body frames -> BvhDocument: Hips with 6 channels, every other joint 3, rotations in ZXY order
// (MotionBuilder style, R = Rz * Rx * Ry, degrees), centimetres, End Sites "<parent>_End".
#include "shared/synth/body_pose.h"
#include "shared/synth/synthesizer.h"

namespace mmrl::synth {

BvhDocument encode_bvh(const Skeleton& skeleton, const BodyFrames& body, double fps);

// Z, X, Y angles (radians) with R = Rz(z) * Rx(x) * Ry(y); handles the x = +-90 degree singularity.
V3 euler_zxy(const Q& q);

}  // namespace mmrl::synth
