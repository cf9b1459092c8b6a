#pragma once
// The spring-trajectory baseline (shared/env/baseline.h) as a Controller for evaluate().
#include "native/eval/evaluate.h"
#include "shared/env/baseline.h"

namespace mmrl::eval {

Controller baseline_controller(BaselineConfig config = {});

}  // namespace mmrl::eval
