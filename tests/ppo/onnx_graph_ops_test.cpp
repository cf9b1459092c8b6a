// The native evaluator's tensor ops against values worked out by hand or by plain loops.
#include <catch2/catch.hpp>

#include <random>

#include "native/onnx/graph_ops.h"

using namespace mmrl::onnx_policy;
using ops::Tensor;

namespace {

Tensor iota(std::vector<int64_t> dims) {
  Tensor t{dims, std::vector<float>(static_cast<size_t>(Tensor::count(dims)))};
  for (size_t i = 0; i < t.data.size(); ++i) t.data[i] = static_cast<float>(i);
  return t;
}

}  // namespace

TEST_CASE("binary ops broadcast as numpy does", "[onnx][ops]") {
  const Tensor a = iota({2, 3});
  const Tensor row{{3}, {10, 20, 30}}, column{{2, 1}, {100, 200}}, scalar{{}, {2}};
  CHECK(ops::binary(a, row, ops::Binary::Add, "t").data == std::vector<float>{10, 21, 32, 13, 24, 35});
  CHECK(ops::binary(a, column, ops::Binary::Sub, "t").data == std::vector<float>{-100, -99, -98, -197, -196, -195});
  CHECK(ops::binary(scalar, a, ops::Binary::Mul, "t").data == std::vector<float>{0, 2, 4, 6, 8, 10});
  const Tensor outer = ops::binary(column, row, ops::Binary::Div, "t");  // [2,1] / [3] -> [2,3]
  CHECK(outer.dims == std::vector<int64_t>{2, 3});
  CHECK(outer.data[5] == Approx(200.0f / 30.0f));
  CHECK_THROWS_WITH(ops::binary(a, Tensor{{2}, {1, 2}}, ops::Binary::Add, "Add 'x'"),
                    Catch::Contains("Add 'x'") && Catch::Contains("do not broadcast"));
}

TEST_CASE("slice, reshape, flatten and concat move the values they should", "[onnx][ops]") {
  const Tensor a = iota({2, 5});
  const Tensor middle = ops::slice(a, {1}, {4}, {1}, "t");
  CHECK(middle.dims == std::vector<int64_t>{2, 3});
  CHECK(middle.data == std::vector<float>{1, 2, 3, 6, 7, 8});
  CHECK(ops::slice(a, {-2}, {1000}, {-1}, "t").data == std::vector<float>{3, 4, 8, 9});  // from the end, clamped
  CHECK(ops::slice(a, {1, 0}, {2, 2}, {0, 1}, "t").data == std::vector<float>{5, 6});
  CHECK_THROWS_WITH(ops::slice(a, {0}, {1}, {2}, "t"), Catch::Contains("axis 2 out of range"));

  const Tensor image = ops::reshape(iota({2, 12}), {-1, 3, 2, 2}, "t");
  CHECK(image.dims == std::vector<int64_t>{2, 3, 2, 2});
  CHECK(ops::reshape(iota({2, 12}), {0, 4, -1}, "t").dims == std::vector<int64_t>{2, 4, 3});
  CHECK_THROWS_WITH(ops::reshape(iota({2, 12}), {5, -1}, "t"), Catch::Contains("cannot reshape"));
  CHECK(ops::flatten(image, 1, "t").dims == std::vector<int64_t>{2, 12});

  const Tensor b = iota({2, 2});
  const Tensor joined = ops::concat({&middle, &b}, 1, "t");
  CHECK(joined.dims == std::vector<int64_t>{2, 5});
  CHECK(joined.data == std::vector<float>{1, 2, 3, 0, 1, 6, 7, 8, 2, 3});
  CHECK_THROWS_WITH(ops::concat({&middle, &image}, 1, "t"), Catch::Contains("do not concatenate"));
}

TEST_CASE("conv2d equals the convolution sum written out", "[onnx][ops]") {
  const int64_t n = 2, c = 3, h = 6, w = 5, m = 4, k = 3;
  std::mt19937 rng(5);
  std::normal_distribution<float> nd;
  Tensor x{{n, c, h, w}, {}}, weight{{m, c, k, k}, {}}, bias{{m}, {}};
  for (Tensor* t : {&x, &weight, &bias}) {
    t->data.resize(static_cast<size_t>(Tensor::count(t->dims)));
    for (float& v : t->data) v = nd(rng);
  }
  const Tensor y = ops::conv2d(x, weight, &bias, "t");
  REQUIRE(y.dims == std::vector<int64_t>{n, m, h - k + 1, w - k + 1});
  for (int64_t s = 0; s < n; ++s)
    for (int64_t o = 0; o < m; ++o)
      for (int64_t r = 0; r + k <= h; ++r)
        for (int64_t q = 0; q + k <= w; ++q) {
          double sum = bias.data[o];
          for (int64_t ch = 0; ch < c; ++ch)
            for (int64_t dy = 0; dy < k; ++dy)
              for (int64_t dx = 0; dx < k; ++dx)
                sum += double(x.data[((s * c + ch) * h + r + dy) * w + q + dx]) * weight.data[((o * c + ch) * k + dy) * k + dx];
          CHECK(y.data[((s * m + o) * (h - k + 1) + r) * (w - k + 1) + q] == Approx(sum).margin(1e-5));
        }
  CHECK_THROWS_WITH(ops::conv2d(iota({1, 2, 4, 4}), weight, &bias, "t"), Catch::Contains("not NCHW"));
}
