#pragma once
// Loads an exported policy with libonnx and runs its graph with Eigen (no libtorch), so the
// native evaluation measures exactly the weights the page loads. Supported ops (graph_ops.h): Gemm,
// MatMul, Add, Sub, Mul, Div, Tanh, Relu, Clip on float tensors with broadcasting, and for a grid
// reading Slice, Reshape, Flatten, Concat and Conv (stride 1, no padding, one group), their int64
// inputs (starts, ends, axes, shape) given as initializers.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "native/onnx/graph_ops.h"
#include "native/onnx/policy_weights.h"

namespace mmrl::onnx_policy {

class OnnxPolicy {
 public:
  // Throws (message says which): unreadable/corrupt file, weights that do not match their checksum
  // (weights_checksum.h; a file without one only when require_checksum is false, to re-export it),
  // checker failure, unsupported op, missing metadata, shapes that do not give [N, 12].
  static OnnxPolicy load(const std::string& path, bool require_checksum = true);
  static OnnxPolicy from_bytes(const std::string& bytes, const std::string& what = "model", bool require_checksum = true);

  void run(const float* obs, int n, float* actions) const;  // n x obs_size -> n x action_size
  int observation_size() const { return obs_size_; }
  int action_size() const { return action_size_; }
  const PolicyMetadata& metadata() const { return meta_; }
  const std::map<std::string, std::string>& metadata_props() const { return props_; }

  // Refuses a policy trained for another task, observation layout or database.
  void check_compatible(const std::string& env, const std::string& observation_layout_json,
                        uint64_t database_id) const;

  using Tensor = ops::Tensor;
  struct Node {
    std::string op;
    std::vector<std::string> inputs, outputs;
    float alpha = 1, beta = 1;
    bool trans_a = false, trans_b = false;
    int64_t axis = 1;  // Flatten's default; Concat requires it
    bool has_axis = false;
  };

 private:
  std::string what_;
  std::string input_, output_;
  int obs_size_ = 0, action_size_ = 0;
  std::vector<Node> nodes_;
  std::map<std::string, std::shared_ptr<const Tensor>> initializers_;
  std::map<std::string, std::vector<int64_t>> int_initializers_;  // Slice / Reshape arguments
  PolicyMetadata meta_;
  std::map<std::string, std::string> props_;
};

// JSON fixture for the wasm parity test: `count` random observations and this evaluator's actions.
void write_parity_fixture(const OnnxPolicy& policy, const std::string& policy_path, const std::string& out_path,
                          int count, uint64_t seed);

}  // namespace mmrl::onnx_policy
