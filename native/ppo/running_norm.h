#pragma once
// Running mean / variance of observations (parallel-merge formula, as gym's RunningMeanStd),
// updated from every batch the rollout sees; normalized = clip((x - mean) / sqrt(var + eps), +-clip)
// (the clip, as in gym/CleanRL, keeps near-constant inputs from blowing up on unusual states).
#include <vector>

namespace mmrl::ppo {

struct RunningNorm {
  std::vector<double> mean, var;
  double count = 1e-4;  // gym's start: a tiny prior at mean 0, var 1
  float epsilon = 1e-8f;
  float clip = 10.0f;  // 0: no clip

  explicit RunningNorm(int dims = 0) : mean(dims, 0.0), var(dims, 1.0) {}
  int dims() const { return static_cast<int>(mean.size()); }
  void update(const float* x, int rows);                    // rows x dims, row-major
  // update() in two halves, so ranks can merge each other's batches (in rank order, same bits everywhere):
  // a batch's mean and population variance, and the merge of such a batch of `rows` rows.
  static void moments(const float* x, int rows, int d, double* batch_mean, double* batch_var);
  void merge(const double* batch_mean, const double* batch_var, double rows);
  void normalize(const float* in, float* out, int rows) const;
  std::vector<float> stddev() const;                        // sqrt(var + eps), what normalize divides by
};

}  // namespace mmrl::ppo
