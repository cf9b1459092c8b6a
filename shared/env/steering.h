#pragma once
// The controller a person drives (keyboard, gamepad stick, touch): a desired ground velocity and facing in
// world space, through the baseline's springs (baseline.h), as the 12 normalized trajectory numbers - the way
// the field's motion-matching demos are walked around, to compare with the RL policy on the same scene.
#include "shared/env/baseline.h"

namespace mmrl {

// velocity: desired world velocity (x, z), m/s (zero: stop). facing: desired world facing (x, z), any length;
// zero keeps facing the way the character faces now. Throws std::invalid_argument on NaN/inf.
void steering_action(const Matcher& m, const Vec2& velocity, const Vec2& facing, const BaselineConfig& springs,
                     float* action12);

}  // namespace mmrl
