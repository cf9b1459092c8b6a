#pragma once
// The tensor operations of an exported policy's graph, on dense row-major float tensors, for the
// native evaluator (onnx_policy.h). Each checks its shapes and throws std::runtime_error naming
// the op (`what`) and the shapes; none allocates more than its output.
#include <cstdint>
#include <string>
#include <vector>

namespace mmrl::onnx_policy::ops {

struct Tensor {
  std::vector<int64_t> dims;  // empty: a scalar
  std::vector<float> data;    // row-major, product of dims values

  int rank() const { return static_cast<int>(dims.size()); }
  static int64_t count(const std::vector<int64_t>& dims);
};

std::string shape_text(const std::vector<int64_t>& dims);  // "[2,3]"

enum class Binary { Add, Sub, Mul, Div };
// Numpy-style (multidirectional) broadcasting, as ONNX defines it.
Tensor binary(const Tensor& a, const Tensor& b, Binary op, const std::string& what);

// 2-D a (or its transpose) times 2-D b (or its transpose).
Tensor matmul(const Tensor& a, bool trans_a, const Tensor& b, bool trans_b, const std::string& what);

// ONNX Slice with steps 1: starts / ends / axes one per sliced axis, negative values count from the end,
// out-of-range values clamp.
Tensor slice(const Tensor& x, const std::vector<int64_t>& starts, const std::vector<int64_t>& ends,
             const std::vector<int64_t>& axes, const std::string& what);

// ONNX Reshape (allowzero 0): one -1 is inferred, a 0 copies the input's dimension.
Tensor reshape(Tensor x, const std::vector<int64_t>& shape, const std::string& what);
Tensor flatten(Tensor x, int64_t axis, const std::string& what);
Tensor concat(const std::vector<const Tensor*>& parts, int64_t axis, const std::string& what);

// 2-D convolution, NCHW input, weight [M, C, kh, kw], optional bias [M]; stride 1, no padding,
// no dilation, one group (the only form the exporter writes; the loader refuses others).
Tensor conv2d(const Tensor& x, const Tensor& weight, const Tensor* bias, const std::string& what);

}  // namespace mmrl::onnx_policy::ops
