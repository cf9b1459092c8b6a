#pragma once
// Actor (policy mean, two hidden layers, plus a learned state-independent log-std) and a
// separate critic of the same shape. Inputs are normalized observations.
//
// With components > 1 the actor is a mixture of that many Gaussians (one mean per component, a
// gate giving their log-weights, one shared log-std). Its deterministic action is the mean of the
// most probable component: where two choices are equally good (left or right of a disc) it takes
// one of them, where a single Gaussian mean would average them into the disc.
#include <string>

#include <torch/torch.h>

namespace mmrl::ppo {

struct MixtureHeads {
  torch::Tensor means;   // [N, K, A]
  torch::Tensor logits;  // [N, K] (unnormalized log-weights)
};

struct AgentImpl : torch::nn::Module {
  AgentImpl(int obs_size, int action_size, int hidden, const std::string& activation, float init_log_std,
            int components = 1);

  torch::Tensor mean(const torch::Tensor& obs);  // deterministic action [N, A]
  MixtureHeads heads(const torch::Tensor& obs);  // every component (K = 1: the one mean, logit 0)
  torch::Tensor value(const torch::Tensor& obs);  // [N]

  torch::nn::Linear actor1{nullptr}, actor2{nullptr}, actor_out{nullptr}, actor_gate{nullptr};
  torch::nn::Linear critic1{nullptr}, critic2{nullptr}, critic_out{nullptr};
  torch::Tensor log_std;
  bool relu = false;
  int components = 1, action_size = 0;

 private:
  torch::Tensor trunk(const torch::Tensor& obs);
};
TORCH_MODULE(Agent);

// Row-wise mean of the most probable component (the first on ties): [N, A].
torch::Tensor most_probable_mean(const MixtureHeads& h);

}  // namespace mmrl::ppo
