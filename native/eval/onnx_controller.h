#pragma once
// An exported policy as a Controller for eval::evaluate (header-only glue: no link dependency).
#include "native/eval/evaluate.h"
#include "native/onnx/onnx_policy.h"

namespace mmrl::eval {

inline Controller onnx_controller(const onnx_policy::OnnxPolicy& policy) {
  return [&policy](tasks::BatchEnv&, const float* obs, int n, float* actions) { policy.run(obs, n, actions); };
}

}  // namespace mmrl::eval
