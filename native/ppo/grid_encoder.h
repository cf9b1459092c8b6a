#pragma once
// Reads the obstacle sensor of a (normalized) observation as an image, as the authors' prototype
// reads its occupancy grid: two 3x3 convolutions over the planes x cells x cells slice, flattened
// and put beside the rest of the observation for the dense layers (PpoConfig::encoder "conv").
#include <string>

#include <torch/torch.h>

namespace mmrl::ppo {

// Where the sensor lies in the observation: planes x cells x cells values from `begin`, plane-major
// then row-major (docs/OBSTACLES.md).
struct GridShape {
  int begin = 0, planes = 0, cells = 0;
  int size() const { return planes * cells * cells; }
};

// The "sensor" slice of an observation layout (ObservationLayout::to_json) and its "sensor_cells"
// param; throws naming what is missing (e.g. the plane task has no sensor to convolve).
GridShape sensor_grid(const std::string& observation_layout_json);

struct GridEncoderImpl : torch::nn::Module {
  GridEncoderImpl(int obs_size, GridShape grid, bool relu);
  // [N, obs_size] -> [N, out_size()]: the convolved grid, then the observation without the sensor.
  torch::Tensor forward(const torch::Tensor& obs);
  int out_size() const;

  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  int obs_size = 0;
  GridShape grid;
  bool relu = false;
};
TORCH_MODULE(GridEncoder);

}  // namespace mmrl::ppo
