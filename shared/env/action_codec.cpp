// Normalization of the trajectory part of the feature, as the database defines it.
#include "shared/env/action_codec.h"

#include "shared/db/features.h"

#include <algorithm>

namespace mmrl {

void encode_action(const Database& db, const float* raw12, float* action12) {
  for (int i = 0; i < ActionLayout::kSize; ++i) {
    const int d = feature::kTrajectoryBegin + i;
    action12[i] = (raw12[i] - db.feature_mean[d]) / db.feature_scale[d];
  }
}

void decode_action(const Database& db, const float* action12, float* raw12) {
  for (int i = 0; i < ActionLayout::kSize; ++i) {
    const int d = feature::kTrajectoryBegin + i;
    raw12[i] = action12[i] * db.feature_scale[d] + db.feature_mean[d];
  }
}

void action_to_world(const Matcher& m, const float* action12, float* out12) {
  float raw[ActionLayout::kSize];
  decode_action(m.database(), action12, raw);
  for (int i = 0; i < 3; ++i) {
    const Vec3 p = m.to_world(Vec3(raw[2 * i], 0.0f, raw[2 * i + 1]));
    const Vec3 dir = m.root_rotation() * Vec3(raw[6 + 2 * i], 0.0f, raw[6 + 2 * i + 1]);
    out12[2 * i] = p.x();
    out12[2 * i + 1] = p.z();
    out12[6 + 2 * i] = dir.x();
    out12[6 + 2 * i + 1] = dir.z();
  }
}

void action_unit_scale(const Database& db, float* scale12) {
  for (int j = 0; j < ActionLayout::kSize; ++j) {
    const int k = feature::kTrajectoryBegin + j;
    scale12[j] = std::max(1e-3f, 0.5f * (db.feature_max[k] - db.feature_min[k]));
  }
}

}  // namespace mmrl
