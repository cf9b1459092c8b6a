// Raw 27-d features from the database's pose data, and their normalization.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "shared/db/database.h"
#include "shared/db/database_pose.h"

namespace mmrl {

namespace {

struct Joints3 {
  Vec3 left_foot, right_foot, hips;
};

Joints3 world_joints(const Database& db, int f, std::vector<Vec3>& P, std::vector<Quat>& R) {
  database_global_pose(db, f, false, P.data(), R.data());
  return {P[db.roles.left_foot], P[db.roles.right_foot], P[db.roles.hips]};
}

void put_xyz(float* out, const Vec3& v) {
  out[0] = v.x(), out[1] = v.y(), out[2] = v.z();
}

}  // namespace

void compute_raw_features(const Database& db, int f, float* out) {
  if (f < 0 || f >= db.frames)
    throw std::out_of_range("compute_raw_features: frame " + std::to_string(f) + " outside [0, " +
                            std::to_string(db.frames) + ")");
  const int c = db.clip_of(f);
  const int start = db.range_starts[c], stop = db.range_stops[c];
  const int J = db.joints();
  std::vector<Vec3> P(J);
  std::vector<Quat> R(J);

  const Quat inv_root = db.root_rotations[f].conjugate();
  const Vec3 root_pos = db.root_positions[f];

  // Positions: world -> root local.
  Joints3 now = world_joints(db, f, P, R);
  put_xyz(out + feature::kLeftFootPos, inv_root * (now.left_foot - root_pos));
  put_xyz(out + feature::kRightFootPos, inv_root * (now.right_foot - root_pos));

  // Velocities: world central differences inside the clip (one-sided at its ends), rotated into the root frame.
  const int a = std::max(start, f - 1), b = std::min(stop - 1, f + 1);
  Vec3 vl = Vec3::Zero(), vr = Vec3::Zero(), vh = Vec3::Zero();
  if (b > a) {
    Joints3 ja = world_joints(db, a, P, R), jb = world_joints(db, b, P, R);
    const float k = db.fps / static_cast<float>(b - a);
    vl = (jb.left_foot - ja.left_foot) * k;
    vr = (jb.right_foot - ja.right_foot) * k;
    vh = (jb.hips - ja.hips) * k;
  }
  put_xyz(out + feature::kLeftFootVel, inv_root * vl);
  put_xyz(out + feature::kRightFootVel, inv_root * vr);
  put_xyz(out + feature::kHipVel, inv_root * vh);

  // Future trajectory of the root, relative to the current root; clamped to the clip's last frame
  // (those frames are not searchable, so the clamp only shapes their own feature).
  for (int i = 0; i < 3; ++i) {
    const int g = std::min(stop - 1, f + feature::kTrajectoryOffsets[i]);
    Vec3 p = inv_root * (db.root_positions[g] - root_pos);
    Vec3 d = inv_root * (db.root_rotations[g] * Vec3::UnitZ());
    out[feature::kTrajPos + 2 * i] = p.x(), out[feature::kTrajPos + 2 * i + 1] = p.z();
    out[feature::kTrajDir + 2 * i] = d.x(), out[feature::kTrajDir + 2 * i + 1] = d.z();
  }
}

void normalize_features(const Database& db, float* v) {
  for (int d = 0; d < feature::kDims; ++d) v[d] = (v[d] - db.feature_mean[d]) / db.feature_scale[d];
}

void denormalize_features(const Database& db, float* v) {
  for (int d = 0; d < feature::kDims; ++d) v[d] = v[d] * db.feature_scale[d] + db.feature_mean[d];
}

}  // namespace mmrl
