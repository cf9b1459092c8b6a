#pragma once
// The look-ahead planner (shared/env/planner.h) as a Controller for evaluate(); obstacle envs only.
#include "native/ppo/evaluate.h"
#include "shared/env/planner.h"

namespace mmrl::ppo {

Controller planner_controller(PlannerConfig config = {});

}  // namespace mmrl::ppo
