#pragma once
// The look-ahead planner (shared/env/planner.h) as a Controller for evaluate(); obstacle envs only.
#include "native/eval/evaluate.h"
#include "shared/env/planner.h"

namespace mmrl::eval {

Controller planner_controller(PlannerConfig config = {});

}  // namespace mmrl::eval
