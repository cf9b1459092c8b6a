#include "native/ppo/agent.h"

#include <cmath>

namespace mmrl::ppo {
namespace {

// CleanRL's layer_init: orthogonal weights, zero bias.
torch::nn::Linear make_layer(int in, int out, double gain) {
  torch::nn::Linear layer(torch::nn::LinearOptions(in, out));
  torch::NoGradGuard no_grad;
  torch::nn::init::orthogonal_(layer->weight, gain);
  torch::nn::init::constant_(layer->bias, 0.0);
  return layer;
}

}  // namespace

AgentImpl::AgentImpl(int obs_size, int action_size, int hidden, const std::string& activation, float init_log_std,
                     std::optional<GridShape> grid)
    : relu(activation == "relu") {
  const double g = std::sqrt(2.0);
  int dense_in = obs_size;
  if (grid) {
    actor_grid = register_module("actor_grid", GridEncoder(obs_size, *grid, relu));
    critic_grid = register_module("critic_grid", GridEncoder(obs_size, *grid, relu));
    dense_in = actor_grid->out_size();
  }
  actor1 = register_module("actor1", make_layer(dense_in, hidden, g));
  actor2 = register_module("actor2", make_layer(hidden, hidden, g));
  actor_out = register_module("actor_out", make_layer(hidden, action_size, 0.01));  // near the mean action
  critic1 = register_module("critic1", make_layer(dense_in, hidden, g));
  critic2 = register_module("critic2", make_layer(hidden, hidden, g));
  critic_out = register_module("critic_out", make_layer(hidden, 1, 1.0));
  log_std = register_parameter("log_std", torch::full({action_size}, init_log_std));
}

torch::Tensor AgentImpl::mean(const torch::Tensor& obs) {
  auto act = [this](const torch::Tensor& x) { return relu ? torch::relu(x) : torch::tanh(x); };
  const torch::Tensor x = actor_grid ? actor_grid->forward(obs) : obs;
  return actor_out->forward(act(actor2->forward(act(actor1->forward(x)))));
}

torch::Tensor AgentImpl::value(const torch::Tensor& obs) {
  auto act = [this](const torch::Tensor& x) { return relu ? torch::relu(x) : torch::tanh(x); };
  const torch::Tensor x = critic_grid ? critic_grid->forward(obs) : obs;
  return critic_out->forward(act(critic2->forward(act(critic1->forward(x))))).squeeze(-1);
}

}  // namespace mmrl::ppo
