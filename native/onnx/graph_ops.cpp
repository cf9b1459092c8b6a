#include "native/onnx/graph_ops.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Dense>

namespace mmrl::onnx_policy::ops {
namespace {

using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MapC = Eigen::Map<const Mat>;

[[noreturn]] void fail(const std::string& what, const std::string& why) { throw std::runtime_error(what + ": " + why); }

// An axis attribute in [-rank, rank) (or [-rank, rank] when `inclusive`) as a non-negative index.
int64_t normalized_axis(int64_t axis, int rank, bool inclusive, const std::string& what) {
  const int64_t hi = inclusive ? rank : rank - 1;
  if (axis < -rank || axis > hi) fail(what, "axis " + std::to_string(axis) + " out of range for rank " + std::to_string(rank));
  return axis < 0 ? axis + rank : axis;
}

// Product of dims [from, to).
int64_t span(const std::vector<int64_t>& dims, int64_t from, int64_t to) {
  int64_t p = 1;
  for (int64_t i = from; i < to; ++i) p *= dims[static_cast<size_t>(i)];
  return p;
}

}  // namespace

int64_t Tensor::count(const std::vector<int64_t>& dims) { return span(dims, 0, static_cast<int64_t>(dims.size())); }

std::string shape_text(const std::vector<int64_t>& dims) {
  std::string s = "[";
  for (size_t i = 0; i < dims.size(); ++i) s += (i ? "," : "") + std::to_string(dims[i]);
  return s + "]";
}

Tensor binary(const Tensor& a, const Tensor& b, Binary op, const std::string& what) {
  const int rank = std::max(a.rank(), b.rank());
  // Right-aligned dims, and the element strides of each input (0 along broadcast axes).
  std::vector<int64_t> out_dims(rank), sa(rank, 0), sb(rank, 0);
  int64_t stride_a = 1, stride_b = 1;
  for (int i = rank - 1; i >= 0; --i) {
    const int ia = i - (rank - a.rank()), ib = i - (rank - b.rank());
    const int64_t da = ia >= 0 ? a.dims[ia] : 1, db = ib >= 0 ? b.dims[ib] : 1;
    if (da != db && da != 1 && db != 1)
      fail(what, "shapes " + shape_text(a.dims) + " and " + shape_text(b.dims) + " do not broadcast");
    out_dims[i] = std::max(da, db);
    if (da != 1) sa[i] = stride_a;
    if (db != 1) sb[i] = stride_b;
    stride_a *= da, stride_b *= db;
  }
  Tensor out{out_dims, std::vector<float>(static_cast<size_t>(Tensor::count(out_dims)))};
  std::vector<int64_t> index(rank, 0);
  int64_t ia = 0, ib = 0;
  for (float& y : out.data) {
    const float x = a.data[static_cast<size_t>(ia)], z = b.data[static_cast<size_t>(ib)];
    switch (op) {
      case Binary::Add: y = x + z; break;
      case Binary::Sub: y = x - z; break;
      case Binary::Mul: y = x * z; break;
      case Binary::Div: y = x / z; break;
    }
    for (int i = rank - 1; i >= 0; --i) {  // odometer step over the output's index
      ia += sa[i], ib += sb[i];
      if (++index[i] < out_dims[i]) break;
      ia -= sa[i] * out_dims[i], ib -= sb[i] * out_dims[i];
      index[i] = 0;
    }
  }
  return out;
}

Tensor matmul(const Tensor& a, bool ta, const Tensor& b, bool tb, const std::string& what) {
  if (a.rank() != 2 || b.rank() != 2) fail(what, "needs 2-D inputs, got " + shape_text(a.dims) + " and " + shape_text(b.dims));
  const MapC A(a.data.data(), a.dims[0], a.dims[1]), B(b.data.data(), b.dims[0], b.dims[1]);
  const int64_t k_a = ta ? a.dims[0] : a.dims[1], k_b = tb ? b.dims[1] : b.dims[0];
  if (k_a != k_b) fail(what, "inner dimensions differ (" + std::to_string(k_a) + " vs " + std::to_string(k_b) + ")");
  Mat y;
  if (ta && tb) y = A.transpose() * B.transpose();
  else if (ta) y = A.transpose() * B;
  else if (tb) y = A * B.transpose();
  else y = A * B;
  return Tensor{{y.rows(), y.cols()}, std::vector<float>(y.data(), y.data() + y.size())};
}

Tensor slice(const Tensor& x, const std::vector<int64_t>& starts, const std::vector<int64_t>& ends,
             const std::vector<int64_t>& axes, const std::string& what) {
  if (starts.size() != ends.size() || starts.size() != axes.size() || starts.empty())
    fail(what, "starts, ends and axes must have one value per sliced axis");
  std::vector<int64_t> begin(x.rank(), 0), dims = x.dims;
  std::vector<bool> seen(x.rank(), false);
  for (size_t k = 0; k < axes.size(); ++k) {
    const int64_t axis = normalized_axis(axes[k], x.rank(), false, what);
    if (seen[axis]) fail(what, "axis " + std::to_string(axes[k]) + " sliced twice");
    seen[axis] = true;
    const int64_t n = x.dims[axis];
    auto clamp = [n](int64_t v) { return std::clamp(v < 0 ? v + n : v, int64_t{0}, n); };
    const int64_t s = clamp(starts[k]), e = clamp(ends[k]);
    begin[axis] = s;
    dims[axis] = std::max(int64_t{0}, e - s);
  }
  Tensor out{dims, std::vector<float>(static_cast<size_t>(Tensor::count(dims)))};
  // Copy runs of the innermost axis; walk the outer axes as an odometer.
  const int rank = x.rank();
  if (out.data.empty() || rank == 0) return out;
  const int64_t run = dims[rank - 1];
  std::vector<int64_t> index(rank, 0);
  for (size_t o = 0; o < out.data.size(); o += static_cast<size_t>(run)) {
    int64_t src = 0;
    for (int i = 0; i < rank; ++i) src = src * x.dims[i] + begin[i] + index[i];
    std::copy_n(x.data.begin() + src, run, out.data.begin() + static_cast<int64_t>(o));
    for (int i = rank - 2; i >= 0; --i) {
      if (++index[i] < dims[i]) break;
      index[i] = 0;
    }
  }
  return out;
}

Tensor reshape(Tensor x, const std::vector<int64_t>& shape, const std::string& what) {
  std::vector<int64_t> dims(shape.size());
  int inferred = -1;
  for (size_t i = 0; i < shape.size(); ++i) {
    if (shape[i] == -1) {
      if (inferred >= 0) fail(what, "more than one -1 in the shape");
      inferred = static_cast<int>(i);
      dims[i] = 1;
    } else if (shape[i] == 0) {
      if (i >= x.dims.size()) fail(what, "a 0 in the shape past the input's rank");
      dims[i] = x.dims[i];
    } else if (shape[i] < 0) {
      fail(what, "negative dimension " + std::to_string(shape[i]));
    } else {
      dims[i] = shape[i];
    }
  }
  const int64_t have = static_cast<int64_t>(x.data.size()), known = Tensor::count(dims);
  if (inferred >= 0) {
    if (known == 0 || have % known != 0) fail(what, "cannot reshape " + shape_text(x.dims) + " to " + shape_text(shape));
    dims[inferred] = have / known;
  } else if (known != have) {
    fail(what, "cannot reshape " + shape_text(x.dims) + " to " + shape_text(shape));
  }
  x.dims = std::move(dims);
  return x;
}

Tensor flatten(Tensor x, int64_t axis, const std::string& what) {
  const int64_t a = normalized_axis(axis, x.rank(), true, what);
  x.dims = {span(x.dims, 0, a), span(x.dims, a, x.rank())};
  return x;
}

Tensor concat(const std::vector<const Tensor*>& parts, int64_t axis, const std::string& what) {
  if (parts.empty()) fail(what, "no inputs");
  const Tensor& first = *parts[0];
  const int64_t a = normalized_axis(axis, first.rank(), false, what);
  std::vector<int64_t> dims = first.dims;
  dims[a] = 0;
  for (const Tensor* p : parts) {
    bool same = p->rank() == first.rank();
    for (int i = 0; same && i < first.rank(); ++i) same = i == a || p->dims[i] == first.dims[i];
    if (!same) fail(what, "shapes " + shape_text(first.dims) + " and " + shape_text(p->dims) + " do not concatenate on axis " + std::to_string(axis));
    dims[a] += p->dims[a];
  }
  Tensor out{dims, {}};
  out.data.reserve(static_cast<size_t>(Tensor::count(dims)));
  const int64_t outer = span(dims, 0, a), inner = span(dims, a + 1, first.rank());
  for (int64_t o = 0; o < outer; ++o)
    for (const Tensor* p : parts) {
      const int64_t run = p->dims[a] * inner;
      out.data.insert(out.data.end(), p->data.begin() + o * run, p->data.begin() + (o + 1) * run);
    }
  return out;
}

Tensor conv2d(const Tensor& x, const Tensor& w, const Tensor* bias, const std::string& what) {
  if (x.rank() != 4 || w.rank() != 4 || w.dims[1] != x.dims[1])
    fail(what, "input " + shape_text(x.dims) + " and weight " + shape_text(w.dims) + " are not NCHW / [M,C,kh,kw]");
  const int64_t n = x.dims[0], c = x.dims[1], h = x.dims[2], wd = x.dims[3];
  const int64_t m = w.dims[0], kh = w.dims[2], kw = w.dims[3], oh = h - kh + 1, ow = wd - kw + 1;
  if (oh < 1 || ow < 1) fail(what, "kernel " + shape_text(w.dims) + " larger than the image " + shape_text(x.dims));
  if (bias && (bias->rank() != 1 || bias->dims[0] != m)) fail(what, "bias " + shape_text(bias->dims) + " is not [" + std::to_string(m) + "]");
  // im2col: one column per output pixel, then a single product with the [M, C*kh*kw] weights.
  const int64_t rows = c * kh * kw, cols = oh * ow;
  Mat patches(rows, cols);
  const MapC weight(w.data.data(), m, rows);
  Tensor out{{n, m, oh, ow}, std::vector<float>(static_cast<size_t>(n * m * cols))};
  for (int64_t s = 0; s < n; ++s) {
    const float* image = x.data.data() + s * c * h * wd;
    for (int64_t ch = 0; ch < c; ++ch)
      for (int64_t dy = 0; dy < kh; ++dy)
        for (int64_t dx = 0; dx < kw; ++dx) {
          const int64_t r = (ch * kh + dy) * kw + dx;
          for (int64_t y = 0; y < oh; ++y)
            for (int64_t xx = 0; xx < ow; ++xx) patches(r, y * ow + xx) = image[(ch * h + y + dy) * wd + xx + dx];
        }
    Eigen::Map<Mat> y(out.data.data() + s * m * cols, m, cols);
    y.noalias() = weight * patches;
    if (bias) y.colwise() += Eigen::Map<const Eigen::VectorXf>(bias->data.data(), m);
  }
  return out;
}

}  // namespace mmrl::onnx_policy::ops
