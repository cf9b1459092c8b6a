// Evaluation episodes: one env, episodes in sequence, per-episode seeds.
#include "shared/env/evaluate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mmrl {

EvalStats evaluate_controller(const EnvPolicy& policy, const EnvFactory& make_env, int episodes, uint64_t seed) {
  if (episodes <= 0) throw std::invalid_argument("evaluate: episodes must be > 0");
  if (!policy || !make_env) throw std::invalid_argument("evaluate: policy and env factory are required");
  std::unique_ptr<Env> env = make_env();
  if (!env) throw std::invalid_argument("evaluate: the env factory returned null");
  std::vector<float> obs(env->observation_size());
  float action[ActionLayout::kSize];
  EvalStats s;
  double sum_return = 0.0, sum_steps = 0.0, sum_t = 0.0, sum_t2 = 0.0;
  for (int e = 0; e < episodes; ++e) {
    std::mt19937_64 rng(seed + static_cast<uint64_t>(e));
    env->reset(rng);
    int steps = 0;
    for (;;) {
      env->observe(obs.data());
      policy(*env, obs.data(), action);
      StepInfo info = env->step(action);
      ++steps;
      sum_return += info.reward;
      if (info.action_invalid) ++s.invalid_actions;
      if (info.done) {
        if (info.success) {
          ++s.successes;
          const double t = steps * static_cast<double>(env->step_seconds());
          sum_t += t;
          sum_t2 += t * t;
        }
        break;
      }
    }
    sum_steps += steps;
  }
  s.episodes = episodes;
  s.success_ratio = static_cast<float>(s.successes) / episodes;
  s.mean_return = static_cast<float>(sum_return / episodes);
  s.mean_steps = static_cast<float>(sum_steps / episodes);
  if (s.successes > 0) {
    const double mean = sum_t / s.successes;
    s.mean_time_to_target = static_cast<float>(mean);
    s.std_time_to_target = static_cast<float>(std::sqrt(std::max(0.0, sum_t2 / s.successes - mean * mean)));
  }
  return s;
}

EvalStats evaluate(const Policy& policy, const EnvFactory& make_env, int episodes, uint64_t seed) {
  if (!policy) throw std::invalid_argument("evaluate: policy is required");
  return evaluate_controller([&policy](const Env&, const float* obs, float* action) { policy(obs, action); },
                             make_env, episodes, seed);
}

}  // namespace mmrl
