#pragma once
// Actor (policy mean, two hidden layers, plus a learned state-independent log-std) and a
// separate critic of the same shape, as CleanRL's ppo_continuous_action. Inputs are normalized
// observations.
#include <string>

#include <torch/torch.h>

namespace mmrl::ppo {

struct AgentImpl : torch::nn::Module {
  AgentImpl(int obs_size, int action_size, int hidden, const std::string& activation, float init_log_std);

  torch::Tensor mean(const torch::Tensor& obs);   // deterministic action [N, A]
  torch::Tensor value(const torch::Tensor& obs);  // [N]

  torch::nn::Linear actor1{nullptr}, actor2{nullptr}, actor_out{nullptr};
  torch::nn::Linear critic1{nullptr}, critic2{nullptr}, critic_out{nullptr};
  torch::Tensor log_std;
  bool relu = false;
};
TORCH_MODULE(Agent);

}  // namespace mmrl::ppo
