#pragma once
// A controller whose every action gets Gaussian noise: std `noise` of each action dim's unit scale
// (BatchEnv::action_affine, the space the policy explores in). Measures how precise a controller
// must be (docs/OBSTACLES.md).
#include <cstdint>

#include "native/eval/evaluate.h"

namespace mmrl::eval {

// The same seed and call sequence give the same noise. noise 0 returns the controller unchanged.
Controller with_action_noise(Controller inner, float noise, uint64_t seed);

}  // namespace mmrl::eval
