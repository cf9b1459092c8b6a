#include "shared/quality/captured_reference.h"

#include <vector>

#include "shared/db/database_pose.h"

namespace mmrl {

QualityMeter captured_quality(const Database& db, QualityThresholds thresholds) {
  QualityMeter meter(db, thresholds);
  std::vector<Vec3> positions(db.joints());
  std::vector<Quat> rotations(db.joints());
  for (size_t c = 0; c < db.range_starts.size(); ++c) {
    meter.begin_sequence();
    for (int f = db.range_starts[c]; f < db.range_stops[c]; ++f) {
      database_global_pose(db, f, false, positions.data(), rotations.data());
      meter.add(PlayedFrame{f, positions.data(), db.root_rotations[f]});
    }
  }
  return meter;
}

}  // namespace mmrl
