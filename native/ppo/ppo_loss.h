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

// Mixture of K diagonal Gaussians sharing log_std: log sum_k softmax(logits)_k N(a; means_k, std).
// actions [N, A], means [N, K, A], logits [N, K] -> [N].
torch::Tensor mixture_log_prob(const torch::Tensor& actions, const torch::Tensor& means, const torch::Tensor& logits,
                               const torch::Tensor& log_std);
// Behaviour cloning of labels [N, A] by a mixture: mean over rows of
// -log sum_k softmax(logits)_k exp(-|label - means_k|^2). For K = 1 it is the squared error
// |label - mean|^2; for K > 1 the nearest component takes the label and the gate learns to pick it.
torch::Tensor mixture_cloning_loss(const torch::Tensor& labels, const torch::Tensor& means, const torch::Tensor& logits);
// Cloning a whole ranking: candidates [N, K, A] (component k's label), target [N, K] (probabilities):
// mean over rows of sum_k |candidate_k - means_k|^2 / K + cross-entropy(target, softmax(logits)).
torch::Tensor ranking_cloning_loss(const torch::Tensor& candidates, const torch::Tensor& target, const torch::Tensor& means,
                                   const torch::Tensor& logits);

}  // namespace mmrl::ppo
