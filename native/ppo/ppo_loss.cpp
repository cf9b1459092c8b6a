#include "native/ppo/ppo_loss.h"

#include <cmath>

namespace mmrl::ppo {

SurrogateTerms clipped_surrogate(const torch::Tensor& new_logprob, const torch::Tensor& old_logprob,
                                 const torch::Tensor& advantages, float clip_coef) {
  const torch::Tensor log_ratio = new_logprob - old_logprob;
  const torch::Tensor ratio = log_ratio.exp();
  SurrogateTerms t;
  {
    torch::NoGradGuard no_grad;
    t.approx_kl = ((ratio - 1) - log_ratio).mean().item<double>();
    t.clip_fraction = ((ratio - 1.0).abs() > clip_coef).to(torch::kFloat).mean().item<double>();
  }
  const torch::Tensor unclipped = -advantages * ratio;
  const torch::Tensor clipped = -advantages * torch::clamp(ratio, 1.0 - clip_coef, 1.0 + clip_coef);
  t.loss = torch::max(unclipped, clipped).mean();
  return t;
}

torch::Tensor value_loss(const torch::Tensor& new_value, const torch::Tensor& old_value,
                         const torch::Tensor& returns, float clip_coef, bool clip) {
  const torch::Tensor unclipped = (new_value - returns).pow(2);
  if (!clip) return 0.5 * unclipped.mean();
  const torch::Tensor v_clipped = old_value + torch::clamp(new_value - old_value, -clip_coef, clip_coef);
  const torch::Tensor clipped = (v_clipped - returns).pow(2);
  return 0.5 * torch::max(unclipped, clipped).mean();
}

torch::Tensor gaussian_log_prob(const torch::Tensor& actions, const torch::Tensor& mean, const torch::Tensor& log_std) {
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  const torch::Tensor z = (actions - mean) * torch::exp(-log_std);
  return (-0.5 * z.pow(2) - log_std - half_log_2pi).sum(-1);
}

torch::Tensor gaussian_entropy(const torch::Tensor& log_std) {
  const double half_log_2pi_e = 0.5 * std::log(2.0 * M_PI * M_E);
  return (log_std + half_log_2pi_e).sum();
}

torch::Tensor cloning_loss(const torch::Tensor& mean, const torch::Tensor& labels) {
  return (mean - labels).pow(2).sum(1).mean();
}

}  // namespace mmrl::ppo
