#include "shared/matcher/trajectory_query.h"

namespace mmrl {

void trajectory_query(const Matcher& m, const Vec3 positions[3], const Vec3 directions[3], float out12[12]) {
  const Database& db = m.database();
  const Quat inv = m.root_rotation().conjugate();
  for (int i = 0; i < 3; ++i) {
    const Vec3 p = m.to_local(positions[i]);
    const Vec3 d = inv * directions[i];
    const int pd = feature::kTrajPos + 2 * i, dd = feature::kTrajDir + 2 * i;
    out12[pd - feature::kTrajectoryBegin] = (p.x() - db.feature_mean[pd]) / db.feature_scale[pd];
    out12[pd + 1 - feature::kTrajectoryBegin] = (p.z() - db.feature_mean[pd + 1]) / db.feature_scale[pd + 1];
    out12[dd - feature::kTrajectoryBegin] = (d.x() - db.feature_mean[dd]) / db.feature_scale[dd];
    out12[dd + 1 - feature::kTrajectoryBegin] = (d.z() - db.feature_mean[dd + 1]) / db.feature_scale[dd + 1];
  }
}

void trajectory_local(const Database& db, const float* t12, Vec2 positions[3], Vec2 directions[3]) {
  auto raw = [&](int d) { return t12[d - feature::kTrajectoryBegin] * db.feature_scale[d] + db.feature_mean[d]; };
  for (int i = 0; i < 3; ++i) {
    const int pd = feature::kTrajPos + 2 * i, dd = feature::kTrajDir + 2 * i;
    positions[i] = Vec2(raw(pd), raw(pd + 1));
    directions[i] = Vec2(raw(dd), raw(dd + 1));
  }
}

}  // namespace mmrl
