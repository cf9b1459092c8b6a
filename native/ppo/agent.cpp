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
                     int components)
    : relu(activation == "relu"), components(components), action_size(action_size) {
  const double g = std::sqrt(2.0);
  actor1 = register_module("actor1", make_layer(obs_size, hidden, g));
  actor2 = register_module("actor2", make_layer(hidden, hidden, g));
  actor_out = register_module("actor_out", make_layer(hidden, components * action_size, 0.01));  // near the mean action
  if (components > 1) {
    actor_gate = register_module("actor_gate", make_layer(hidden, components, 0.01));  // near-equal weights
    // Components that start on the same mean get the same gradients and stay together; spread them.
    torch::NoGradGuard no_grad;
    actor_out->bias.normal_(0.0, 0.5);
  }
  critic1 = register_module("critic1", make_layer(obs_size, hidden, g));
  critic2 = register_module("critic2", make_layer(hidden, hidden, g));
  critic_out = register_module("critic_out", make_layer(hidden, 1, 1.0));
  log_std = register_parameter("log_std", torch::full({action_size}, init_log_std));
}

torch::Tensor AgentImpl::trunk(const torch::Tensor& obs) {
  auto act = [this](const torch::Tensor& x) { return relu ? torch::relu(x) : torch::tanh(x); };
  return act(actor2->forward(act(actor1->forward(obs))));
}

torch::Tensor AgentImpl::mean(const torch::Tensor& obs) {
  if (components == 1) return actor_out->forward(trunk(obs));
  return most_probable_mean(heads(obs));
}

MixtureHeads AgentImpl::heads(const torch::Tensor& obs) {
  const torch::Tensor h = trunk(obs);
  MixtureHeads out;
  out.means = actor_out->forward(h).view({obs.size(0), components, action_size});
  out.logits = components > 1 ? actor_gate->forward(h) : torch::zeros({obs.size(0), 1});
  return out;
}

torch::Tensor AgentImpl::value(const torch::Tensor& obs) {
  auto act = [this](const torch::Tensor& x) { return relu ? torch::relu(x) : torch::tanh(x); };
  return critic_out->forward(act(critic2->forward(act(critic1->forward(obs))))).squeeze(-1);
}

torch::Tensor most_probable_mean(const MixtureHeads& h) {
  const torch::Tensor k = h.logits.argmax(1);  // first maximum, as ONNX Hardmax
  const int64_t a = h.means.size(2);
  return h.means.gather(1, k.view({-1, 1, 1}).expand({-1, 1, a})).squeeze(1);
}

}  // namespace mmrl::ppo
