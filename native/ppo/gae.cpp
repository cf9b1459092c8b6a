#include "native/ppo/gae.h"

namespace mmrl::ppo {

void compute_gae(const float* rewards, const float* values, const float* dones, const float* last_values,
                 int steps, int n, float gamma, float lambda, float* advantages, float* returns) {
  for (int i = 0; i < n; ++i) {
    float next_advantage = 0.0f;
    for (int t = steps - 1; t >= 0; --t) {
      const int k = t * n + i;
      const float next_value = t == steps - 1 ? last_values[i] : values[k + n];
      const float not_done = 1.0f - dones[k];
      const float delta = rewards[k] + gamma * next_value * not_done - values[k];
      next_advantage = delta + gamma * lambda * not_done * next_advantage;
      advantages[k] = next_advantage;
      returns[k] = next_advantage + values[k];
    }
  }
}

}  // namespace mmrl::ppo
