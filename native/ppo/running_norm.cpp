#include "native/ppo/running_norm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmrl::ppo {

void RunningNorm::moments(const float* x, int rows, int d, double* batch_mean, double* batch_var) {
  std::fill(batch_mean, batch_mean + d, 0.0);
  std::fill(batch_var, batch_var + d, 0.0);
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < d; ++j) batch_mean[j] += x[r * d + j];
  for (int j = 0; j < d; ++j) batch_mean[j] /= rows;
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < d; ++j) {
      const double e = x[r * d + j] - batch_mean[j];
      batch_var[j] += e * e;
    }
  for (int j = 0; j < d; ++j) batch_var[j] /= rows;  // population variance, as numpy's var
}

void RunningNorm::merge(const double* batch_mean, const double* batch_var, double rows) {
  // Chan et al. merge of (mean, var, count) with the batch's.
  const int d = dims();
  const double total = count + rows;
  for (int j = 0; j < d; ++j) {
    const double delta = batch_mean[j] - mean[j];
    const double m2 = var[j] * count + batch_var[j] * rows + delta * delta * count * rows / total;
    mean[j] += delta * rows / total;
    var[j] = m2 / total;
  }
  count = total;
}

void RunningNorm::update(const float* x, int rows) {
  if (rows <= 0) return;
  const int d = dims();
  std::vector<double> batch_mean(d), batch_var(d);
  moments(x, rows, d, batch_mean.data(), batch_var.data());
  merge(batch_mean.data(), batch_var.data(), rows);
}

void RunningNorm::normalize(const float* in, float* out, int rows) const {
  const int d = dims();
  const std::vector<float> s = stddev();
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < d; ++j) {
      const float v = (in[r * d + j] - static_cast<float>(mean[j])) / s[j];  // float, as the ONNX graph
      out[r * d + j] = clip > 0 ? std::min(clip, std::max(-clip, v)) : v;
    }
}

std::vector<float> RunningNorm::stddev() const {
  std::vector<float> s(mean.size());
  for (size_t j = 0; j < s.size(); ++j) s[j] = static_cast<float>(std::sqrt(var[j] + epsilon));
  return s;
}

}  // namespace mmrl::ppo
