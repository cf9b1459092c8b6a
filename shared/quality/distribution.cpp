#include "shared/quality/distribution.h"

#include <algorithm>
#include <cmath>

namespace mmrl {
namespace {

double percentile(const std::vector<float>& sorted, double q) {
  const double x = q * (sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(x));
  const size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (x - i) * (sorted[j] - sorted[i]);
}

}  // namespace

Distribution summarize(std::vector<float> values) {
  Distribution d;
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (float v : values) sum += v;
  d.samples = static_cast<int>(values.size());
  d.mean = sum / values.size();
  d.p50 = percentile(values, 0.50);
  d.p95 = percentile(values, 0.95);
  d.p99 = percentile(values, 0.99);
  d.max = values.back();
  return d;
}

}  // namespace mmrl
