#pragma once
// Runs a set of evaluation episodes with a policy or a controller. Episode e is reset with
// mt19937_64(seed + e), so two policies evaluated with the same seed face the same start
// frames, headings and goals.
#include <functional>
#include <memory>

#include "shared/env/env.h"

namespace mmrl {

struct EvalStats {
  int episodes = 0;
  int successes = 0;
  float success_ratio = 0.0f;
  float mean_time_to_target = 0.0f;  // seconds, over successful episodes (0 if none)
  float std_time_to_target = 0.0f;   // population std, same episodes
  float mean_return = 0.0f;          // undiscounted sum of rewards, all episodes
  float mean_steps = 0.0f;
  int invalid_actions = 0;
};

using Policy = std::function<void(const float* obs, float* action)>;                      // e.g. ONNX
using EnvPolicy = std::function<void(const Env& env, const float* obs, float* action)>;  // e.g. baseline
using EnvFactory = std::function<std::unique_ptr<Env>()>;

EvalStats evaluate(const Policy& policy, const EnvFactory& make_env, int episodes, uint64_t seed);
EvalStats evaluate_controller(const EnvPolicy& policy, const EnvFactory& make_env, int episodes, uint64_t seed);

}  // namespace mmrl
