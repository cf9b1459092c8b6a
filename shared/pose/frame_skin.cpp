#include "shared/pose/frame_skin.h"

#include <stdexcept>

#include "shared/db/database_pose.h"
#include "shared/pose/skinning.h"

namespace mmrl {

void frame_skin(const Database& db, const std::vector<Vec3>& rest, int frame, const Quat& root_rotation,
                const Vec3& root_position, float* out) {
  if (frame < 0 || frame >= db.frames) throw std::out_of_range("frameSkin: frame out of range");
  const int J = db.joints();
  std::vector<Vec3> P(J);
  std::vector<Quat> R(J);
  database_global_pose(db, frame, true, P.data(), R.data());
  for (int j = 0; j < J; ++j) P[j] = root_rotation * P[j] + root_position, R[j] = (root_rotation * R[j]).normalized();
  skin_matrices(rest, P.data(), R.data(), out);
}

}  // namespace mmrl
