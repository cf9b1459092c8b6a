#pragma once
// An exported policy as a Controller for ppo::evaluate (header-only glue: no link dependency).
#include "native/onnx/onnx_policy.h"
#include "native/ppo/evaluate.h"

namespace mmrl::onnx_policy {

inline ppo::Controller onnx_controller(const OnnxPolicy& policy) {
  return [&policy](ppo::BatchEnv&, const float* obs, int n, float* actions) { policy.run(obs, n, actions); };
}

}  // namespace mmrl::onnx_policy
