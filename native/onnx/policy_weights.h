#pragma once
// A trained policy's deterministic part as plain data: observation normalization, then dense
// layers (row-major weight [out x in], as torch stores it) with an activation between them.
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
  std::vector<DenseLayer> layers;        // activation after every layer but the last
  std::string activation = "tanh";       // "tanh" or "relu"
  PolicyMetadata meta;

  int observation_size() const { return static_cast<int>(obs_mean.size()); }
  int action_size() const { return layers.empty() ? 0 : layers.back().out; }
};

}  // namespace mmrl::onnx_policy
