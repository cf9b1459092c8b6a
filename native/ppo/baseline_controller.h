#pragma once
// The spring-trajectory baseline (shared/env/baseline.h) as a Controller for evaluate().
#include "native/ppo/evaluate.h"
#include "shared/env/baseline.h"

namespace mmrl::ppo {

Controller baseline_controller(BaselineConfig config = {});

}  // namespace mmrl::ppo
