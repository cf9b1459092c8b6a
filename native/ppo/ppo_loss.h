#pragma once
// PPO's loss terms, as in CleanRL's ppo_continuous_action.py (kept apart so tests can check them).
#include <torch/torch.h>

namespace mmrl::ppo {

struct SurrogateTerms {
  torch::Tensor loss;     // mean of max(-A r, -A clip(r, 1-e, 1+e))
  double approx_kl = 0;   // mean((r - 1) - log r), Schulman's low-variance estimator
  double clip_fraction = 0;
};

SurrogateTerms clipped_surrogate(const torch::Tensor& new_logprob, const torch::Tensor& old_logprob,
                                 const torch::Tensor& advantages, float clip_coef);

// 0.5 * mean squared error; with clip, CleanRL's max(unclipped, clipped-around-old-value).
torch::Tensor value_loss(const torch::Tensor& new_value, const torch::Tensor& old_value,
                         const torch::Tensor& returns, float clip_coef, bool clip);

// Diagonal Gaussian with a state-independent log-std (one per action dim).
torch::Tensor gaussian_log_prob(const torch::Tensor& actions, const torch::Tensor& mean, const torch::Tensor& log_std);
torch::Tensor gaussian_entropy(const torch::Tensor& log_std);  // per sample (scalar: same for all)

// Behaviour cloning (the optional teacher term): mean over rows of |mean - label|^2.
torch::Tensor cloning_loss(const torch::Tensor& mean, const torch::Tensor& labels);

}  // namespace mmrl::ppo
