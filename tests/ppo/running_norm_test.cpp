#include <catch2/catch.hpp>

#include <random>

#include "native/ppo/running_norm.h"

using mmrl::ppo::RunningNorm;

TEST_CASE("running normalization equals mean/var over all data seen", "[ppo][norm]") {
  std::mt19937 rng(3);
  std::normal_distribution<float> nd(2.0f, 3.0f);
  const int dims = 3;
  RunningNorm norm(dims);
  std::vector<float> all;
  for (int batch : {1, 7, 64, 5}) {
    std::vector<float> x(batch * dims);
    for (int r = 0; r < batch; ++r)
      for (int j = 0; j < dims; ++j) x[r * dims + j] = nd(rng) * (j + 1) + j;
    norm.update(x.data(), batch);
    all.insert(all.end(), x.begin(), x.end());
  }
  const int rows = static_cast<int>(all.size()) / dims;
  // numpy-style: mean and population variance of the concatenated batches (the 1e-4 prior is negligible).
  for (int j = 0; j < dims; ++j) {
    double m = 0, v = 0;
    for (int r = 0; r < rows; ++r) m += all[r * dims + j];
    m /= rows;
    for (int r = 0; r < rows; ++r) v += (all[r * dims + j] - m) * (all[r * dims + j] - m);
    v /= rows;
    CHECK(norm.mean[j] == Approx(m).epsilon(1e-4));
    CHECK(norm.var[j] == Approx(v).epsilon(1e-4));
  }
  CHECK(norm.count == Approx(rows + 1e-4));

  std::vector<float> out(all.size());
  norm.normalize(all.data(), out.data(), rows);
  const auto s = norm.stddev();
  CHECK(out[4] == Approx((all[4] - norm.mean[1]) / s[1]));
}
