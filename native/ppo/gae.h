#pragma once
// Generalized advantage estimation over a rollout stored time-major: index t * n + i
// (step t, env i). dones[t*n+i] = 1 when the episode ended with step t (terminal: no bootstrap).
// The rollout's last step bootstraps from last_values (the value of the observation after it).
#include <vector>

namespace mmrl::ppo {

void compute_gae(const float* rewards, const float* values, const float* dones, const float* last_values,
                 int steps, int n, float gamma, float lambda, float* advantages, float* returns);

}  // namespace mmrl::ppo
