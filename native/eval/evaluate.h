#pragma once
// Fixed evaluation episodes: env i of a batch of `episodes` envs plays exactly one episode,
// all seeded from one seed, so every controller sees the same starts and goals.
#include <functional>
#include <vector>

#include "native/tasks/batch_env.h"

namespace mmrl::eval {

using tasks::BatchEnv;

// Writes n actions (n x 12) for n raw observations; `batch` lets a controller look at the envs.
using Controller = std::function<void(BatchEnv& batch, const float* obs, int n, float* actions)>;

struct EvalResult {
  int episodes = 0, successes = 0, collisions = 0;
  double success_ratio = 0;
  double mean_return = 0;
  // Time to target over the successful episodes (seconds).
  double time_mean = 0, time_std = 0, time_median = 0;
  double seconds = 0;  // wall time the evaluation took
  std::vector<int> lengths;        // steps per episode
  std::vector<uint8_t> success;    // per episode
};

// `batch` must hold one env per episode. step_seconds converts steps to time.
EvalResult evaluate(BatchEnv& batch, const Controller& controller, uint64_t seed, float step_seconds);

}  // namespace mmrl::eval
