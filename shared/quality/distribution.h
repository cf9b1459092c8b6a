#pragma once
// Summary of a sample of values: mean and upper percentiles (what the quality report prints).
#include <vector>

namespace mmrl {

struct Distribution {
  int samples = 0;
  double mean = 0, p50 = 0, p95 = 0, p99 = 0, max = 0;
};

// Percentiles by linear interpolation between order statistics; an empty sample gives zeros.
Distribution summarize(std::vector<float> values);

}  // namespace mmrl
