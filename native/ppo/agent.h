#pragma once
// Actor (policy mean, two hidden layers, plus a learned state-independent log-std) and a
// separate critic of the same shape, as CleanRL's ppo_continuous_action. Inputs are normalized
// observations. With a grid (encoder "conv") actor and critic each read the sensor through their
// own GridEncoder before the dense layers.
#include <optional>
#include <string>

#include <torch/torch.h>

#include "native/ppo/grid_encoder.h"

namespace mmrl::ppo {

struct AgentImpl : torch::nn::Module {
  AgentImpl(int obs_size, int action_size, int hidden, const std::string& activation, float init_log_std,
            std::optional<GridShape> grid = std::nullopt);

  torch::Tensor mean(const torch::Tensor& obs);   // deterministic action [N, A]
  torch::Tensor value(const torch::Tensor& obs);  // [N]

  GridEncoder actor_grid{nullptr}, critic_grid{nullptr};  // null without a grid
  torch::nn::Linear actor1{nullptr}, actor2{nullptr}, actor_out{nullptr};
  torch::nn::Linear critic1{nullptr}, critic2{nullptr}, critic_out{nullptr};
  torch::Tensor log_std;
  bool relu = false;
};
TORCH_MODULE(Agent);

}  // namespace mmrl::ppo
