#pragma once
// A trained policy's deterministic part as plain data: observation normalization, optionally the
// sensor read as an image by convolutions (encoder "conv"), then dense layers (row-major weight
// [out x in], as torch stores it) with an activation between them.
// The trainer fills it; the exporter writes it to ONNX; the native evaluator reads ONNX back.
#include <cstdint>
#include <string>
#include <vector>

namespace mmrl::onnx_policy {

struct DenseLayer {
  int in = 0, out = 0;
  std::vector<float> weight;  // out * in
  std::vector<float> bias;    // out
};

// An unpadded, stride-1 2-D convolution; weight [out, in, kernel, kernel] as torch stores it.
struct ConvLayer {
  int in = 0, out = 0, kernel = 0;
  std::vector<float> weight;  // out * in * kernel * kernel
  std::vector<float> bias;    // out
};

// The normalized observation's values [begin, begin + planes * cells * cells) read as a planes x
// cells x cells image through `convs` (activation after each), flattened, then put before the rest
// of the observation: [conv features, obs before begin, obs after the grid] (ppo::GridEncoder).
struct GridReading {
  int begin = 0, planes = 0, cells = 0;
  std::vector<ConvLayer> convs;  // empty: the dense layers read the observation as it is

  int size() const { return planes * cells * cells; }
  // Values the dense layers read: conv features plus the observation without the grid.
  int dense_input_size(int observation_size) const {
    if (convs.empty()) return observation_size;
    int side = cells;
    for (const ConvLayer& c : convs) side -= c.kernel - 1;
    return convs.back().out * side * side + observation_size - size();
  }
};

struct PolicyMetadata {
  std::string env;                      // "plane", "obstacles"
  std::string observation_layout_json;
  std::string action_layout_json;
  uint64_t database_id = 0;
  int64_t training_steps = 0;
  uint64_t seed = 0;
  std::string command_line;
};

struct PolicyWeights {
  std::vector<float> obs_mean, obs_std;  // obs_size each: x_norm = clip((x - mean) / std, +-obs_clip)
  float obs_clip = 0.0f;                 // 0: no clip
  GridReading grid;
  std::vector<DenseLayer> layers;        // activation after every layer but the last
  std::string activation = "tanh";       // "tanh" or "relu"
  PolicyMetadata meta;

  int observation_size() const { return static_cast<int>(obs_mean.size()); }
  int action_size() const { return layers.empty() ? 0 : layers.back().out; }
};

}  // namespace mmrl::onnx_policy
