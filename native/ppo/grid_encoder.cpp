#include "native/ppo/grid_encoder.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace mmrl::ppo {
namespace {

constexpr int kChannels1 = 16, kChannels2 = 32, kKernel = 3;

// CleanRL's layer_init for a convolution: orthogonal weights (gain sqrt 2), zero bias.
torch::nn::Conv2d make_conv(int in, int out) {
  torch::nn::Conv2d conv(torch::nn::Conv2dOptions(in, out, kKernel));
  torch::NoGradGuard no_grad;
  torch::nn::init::orthogonal_(conv->weight, std::sqrt(2.0));
  torch::nn::init::constant_(conv->bias, 0.0);
  return conv;
}

}  // namespace

GridShape sensor_grid(const std::string& observation_layout_json) {
  using nlohmann::json;
  const json layout = json::parse(observation_layout_json, nullptr, false);
  if (layout.is_discarded() || !layout.is_object() || !layout.contains("slices"))
    throw std::runtime_error("encoder conv: the observation layout is not an ObservationLayout");
  const json* sensor = nullptr;
  for (const json& s : layout["slices"])
    if (s.value("name", "") == "sensor") sensor = &s;
  if (!sensor)
    throw std::runtime_error("encoder conv: the observation has no \"sensor\" slice to read as a grid (use encoder mlp)");
  const json params = layout.value("params", json::object());
  if (!params.contains("sensor_cells") || !params["sensor_cells"].is_number())
    throw std::runtime_error("encoder conv: the observation layout has no sensor_cells param");
  GridShape g;
  g.begin = sensor->at("begin").get<int>();
  g.cells = static_cast<int>(params["sensor_cells"].get<double>());
  const int size = sensor->at("size").get<int>(), plane = g.cells * g.cells;
  // Two unpadded 3x3 convolutions take 2 cells off each side.
  if (g.cells < 2 * (kKernel - 1) + 1 || size % plane != 0)
    throw std::runtime_error("encoder conv: a sensor of " + std::to_string(size) + " values is not planes x " +
                             std::to_string(g.cells) + " x " + std::to_string(g.cells) + " cells (at least 5)");
  g.planes = size / plane;
  return g;
}

GridEncoderImpl::GridEncoderImpl(int obs_size_, GridShape grid_, bool relu_)
    : obs_size(obs_size_), grid(grid_), relu(relu_) {
  if (grid.begin < 0 || grid.planes <= 0 || grid.begin + grid.size() > obs_size)
    throw std::invalid_argument("GridEncoder: the sensor grid does not fit the observation");
  conv1 = register_module("conv1", make_conv(grid.planes, kChannels1));
  conv2 = register_module("conv2", make_conv(kChannels1, kChannels2));
}

int GridEncoderImpl::out_size() const {
  const int side = grid.cells - 2 * (kKernel - 1);
  return kChannels2 * side * side + obs_size - grid.size();
}

torch::Tensor GridEncoderImpl::forward(const torch::Tensor& obs) {
  auto act = [this](const torch::Tensor& x) { return relu ? torch::relu(x) : torch::tanh(x); };
  const int64_t n = obs.size(0), end = grid.begin + grid.size();
  const torch::Tensor image = obs.slice(1, grid.begin, end).reshape({n, grid.planes, grid.cells, grid.cells});
  const torch::Tensor features = act(conv2->forward(act(conv1->forward(image)))).flatten(1);
  return torch::cat({features, obs.slice(1, 0, grid.begin), obs.slice(1, end, obs_size)}, 1);
}

}  // namespace mmrl::ppo
