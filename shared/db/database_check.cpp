#include "shared/db/database_check.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mmrl {
namespace {

std::string num(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

std::string where(const Database& db, int f) {
  std::string s = "frame " + std::to_string(f);
  if (f >= 0 && f < db.frames && !db.range_starts.empty()) {
    const int c = db.clip_of(f);
    if (c >= 0 && c < static_cast<int>(db.clip_names.size())) s += " (clip '" + db.clip_names[c] + "')";
  }
  return s;
}

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw std::runtime_error(field + ": " + what);
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void check_quat(const Database& db, const Quat& q, const char* field, int f, int joint) {
  const float n = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!(std::abs(n - 1.0f) < 1e-2f)) {
    std::string j = joint < 0 ? "" : ", joint " + std::to_string(joint) + " '" + db.skeleton.names[joint] + "'";
    bad(field, where(db, f) + j + ": quaternion (" + num(q.w()) + ", " + num(q.x()) + ", " + num(q.y()) + ", " +
                   num(q.z()) + ") is not a unit rotation (length " + num(n) + ")");
  }
}

void check_vec(const Database& db, const Vec3& v, const char* field, int f, float limit, const char* unit) {
  if (!finite(v) || !(v.norm() <= limit))
    bad(field, where(db, f) + ": (" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ") is not finite or beyond " +
                   num(limit) + " " + unit);
}

}  // namespace

void check_database_values(const Database& db) {
  const int J = db.joints(), F = db.frames;
  for (int j = 0; j < J; ++j)
    if (!finite(db.skeleton.offsets[j]) || !(db.skeleton.offsets[j].norm() <= kMaxLocalOffset))
      bad("skeleton offsets", "joint " + std::to_string(j) + " '" + db.skeleton.names[j] + "' has offset (" +
                                  num(db.skeleton.offsets[j].x()) + ", " + num(db.skeleton.offsets[j].y()) + ", " +
                                  num(db.skeleton.offsets[j].z()) + ")");
  for (int f = 0; f < F; ++f) {
    for (int j = 0; j < J; ++j) check_quat(db, db.rotation(f, j), "rotations", f, j);
    check_quat(db, db.root_rotations[f], "root rotations", f, -1);
    check_vec(db, db.hip_positions[f], "hip positions", f, kMaxLocalOffset, "m");
    check_vec(db, db.root_positions[f], "root positions", f, kMaxWorldPosition, "m");
    check_vec(db, db.root_velocities[f], "root velocities", f, kMaxRootSpeed, "m/s");
    check_vec(db, db.root_angular_velocities[f], "root angular velocities", f, kMaxRootAngularSpeed, "rad/s");
    const float* x = db.feature(f);
    for (int d = 0; d < feature::kDims; ++d)
      if (!std::isfinite(x[d])) bad("features", where(db, f) + ", dimension " + std::to_string(d) + " is " + num(x[d]));
  }
  for (int d = 0; d < feature::kDims; ++d) {
    const std::string dim = "dimension " + std::to_string(d) + " is ";
    if (!std::isfinite(db.feature_mean[d])) bad("feature mean", dim + num(db.feature_mean[d]));
    if (!(std::isfinite(db.feature_scale[d]) && db.feature_scale[d] > 0.0f))
      bad("feature scale", dim + num(db.feature_scale[d]) + " (must be finite and > 0)");
    if (!(std::isfinite(db.feature_min[d]) && std::isfinite(db.feature_max[d]) && db.feature_min[d] <= db.feature_max[d]))
      bad("feature range", dim + "[" + num(db.feature_min[d]) + ", " + num(db.feature_max[d]) + "]");
  }
  for (size_t b = 0; b < db.block_weights.size(); ++b)
    if (!(std::isfinite(db.block_weights[b]) && db.block_weights[b] >= 0.0f))
      bad("block weights", "block " + std::to_string(b) + " is " + num(db.block_weights[b]));
  // A search may return a searchable frame, and its trajectory feature looks 60 frames ahead.
  const int ahead = feature::kTrajectoryOffsets[2];
  for (size_t c = 0; c < db.clip_names.size(); ++c)
    for (int f = db.range_starts[c]; f < db.range_stops[c]; ++f)
      if (db.searchable[f] && f + ahead >= db.range_stops[c])
        bad("searchable", where(db, f) + " is marked searchable but its " + std::to_string(ahead) +
                              "-frame look-ahead runs past the clip's end (frame " + std::to_string(db.range_stops[c]) + ")");
}

std::vector<std::string> check_database_usable(const Database& db) {
  check_database_values(db);
  const int ahead = feature::kTrajectoryOffsets[2];
  std::vector<std::string> warnings;
  int searchable = 0;
  for (uint8_t s : db.searchable) searchable += s;
  for (size_t c = 0; c < db.clip_names.size(); ++c) {
    const int n = db.range_stops[c] - db.range_starts[c];
    if (n <= ahead)
      warnings.push_back("clip '" + db.clip_names[c] + "' has " + std::to_string(n) + " frames, fewer than the " +
                         std::to_string(ahead + 1) + " a searchable frame needs: it is never jumped to");
  }
  if (searchable == 0)
    throw std::runtime_error("no frame is searchable: every clip is shorter than " + std::to_string(ahead + 1) +
                             " frames (" + num((ahead + 1) / db.fps) + " s), so a search has nothing to return");
  return warnings;
}

}  // namespace mmrl
