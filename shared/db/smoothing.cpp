#include "shared/db/smoothing.h"

#include <algorithm>
#include <cmath>

namespace mmrl {

std::vector<Vec3> smooth_series(const std::vector<Vec3>& in, float sigma_frames) {
  const int n = static_cast<int>(in.size());
  if (sigma_frames <= 0.0f || n < 3) return in;
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0f * sigma_frames)));
  std::vector<Vec3> out(n);
  for (int i = 0; i < n; ++i) {
    // Weighted least squares of a + b*(j-i): the fitted value at i is a.
    double s0 = 0, s1 = 0, s2 = 0;
    Eigen::Vector3d t0 = Eigen::Vector3d::Zero(), t1 = Eigen::Vector3d::Zero();
    for (int j = std::max(0, i - radius); j <= std::min(n - 1, i + radius); ++j) {
      double d = j - i;
      double w = std::exp(-0.5 * d * d / (double(sigma_frames) * sigma_frames));
      Eigen::Vector3d v = in[j].cast<double>();
      s0 += w, s1 += w * d, s2 += w * d * d;
      t0 += w * v, t1 += w * d * v;
    }
    double det = s0 * s2 - s1 * s1;
    Eigen::Vector3d a = det > 1e-12 * s0 * s0 ? Eigen::Vector3d((s2 * t0 - s1 * t1) / det) : Eigen::Vector3d(t0 / s0);
    out[i] = a.cast<float>();
  }
  return out;
}

}  // namespace mmrl
