#include "shared/pose/skinning.h"

namespace mmrl {

std::vector<Vec3> rest_positions(const Skeleton& s) {
  std::vector<Vec3> rest(s.size(), Vec3::Zero());
  for (int j = 1; j < s.size(); ++j) rest[j] = rest[s.parents[j]] + s.offsets[j];
  return rest;
}

void skin_matrices(const std::vector<Vec3>& rest, const Vec3* P, const Quat* R, float* out) {
  for (size_t j = 0; j < rest.size(); ++j, out += kSkinFloats) {
    const Eigen::Matrix3f m = R[j].toRotationMatrix();
    const Vec3 t = P[j] - m * rest[j];
    for (int r = 0; r < 3; ++r) {
      out[4 * r] = m(r, 0), out[4 * r + 1] = m(r, 1), out[4 * r + 2] = m(r, 2), out[4 * r + 3] = t[r];
    }
  }
}

}  // namespace mmrl
