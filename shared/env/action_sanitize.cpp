// The guard between a policy's raw output and the search: reject non-finite, clamp the rest.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/db/features.h"
#include "shared/env/matching_step.h"

namespace mmrl {

bool sanitize_action(const Database& db, const float* in12, float* out12) {
  if (db.feature_min.size() != static_cast<size_t>(feature::kDims) ||
      db.feature_max.size() != static_cast<size_t>(feature::kDims))
    throw std::invalid_argument("sanitize_action: the database has no feature_min/max");
  for (int i = 0; i < ActionLayout::kSize; ++i)
    if (!std::isfinite(in12[i])) return false;
  for (int i = 0; i < ActionLayout::kSize; ++i) {
    const int d = feature::kTrajectoryBegin + i;
    out12[i] = std::min(std::max(in12[i], db.feature_min[d]), db.feature_max[d]);
  }
  return true;
}

}  // namespace mmrl
