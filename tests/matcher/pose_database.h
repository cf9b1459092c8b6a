#pragma once
// A small hand-built Database with a real pose (8 joints), smooth per-clip motion and smooth
// features: enough for the matcher without the database builder.
#include <cmath>
#include <random>

#include "shared/anim/quat.h"
#include "shared/db/database.h"

namespace mmrl::test {

struct PoseDatabaseOptions {
  int clips = 4;
  int frames_per_clip = 400;
  Vec3 root_velocity = Vec3(0, 0, 1);           // same for every frame when set_root_motion
  Vec3 root_angular_velocity = Vec3::Zero();
  bool constant_root_motion = false;            // else clip c walks at 0.8 + 0.3c m/s, turning 0.2(c-1) rad/s
  uint64_t seed = 1;
};

inline Database pose_database(const PoseDatabaseOptions& o = {}) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  Database db;
  db.fps = 60.0f;
  db.skeleton.names = {"root", "hips", "spine", "head", "left_leg", "left_foot", "right_leg", "right_foot"};
  db.skeleton.parents = {-1, 0, 1, 2, 1, 4, 1, 6};
  db.skeleton.offsets = {Vec3::Zero(),          Vec3(0, 0.9f, 0),       Vec3(0, 0.3f, 0),  Vec3(0, 0.4f, 0),
                         Vec3(0.1f, -0.05f, 0), Vec3(0, -0.85f, 0),     Vec3(-0.1f, -0.05f, 0), Vec3(0, -0.85f, 0)};
  const int J = db.skeleton.size();
  db.frames = o.clips * o.frames_per_clip;
  db.rotations.resize(static_cast<size_t>(db.frames) * J);
  db.hip_positions.resize(db.frames);
  db.root_positions.assign(db.frames, Vec3::Zero());
  db.root_rotations.assign(db.frames, Quat::Identity());
  db.root_velocities.resize(db.frames);
  db.root_angular_velocities.resize(db.frames);
  db.contacts.assign(db.frames, {0, 0});
  db.features.resize(static_cast<size_t>(db.frames) * feature::kDims);
  db.searchable.assign(db.frames, 1);
  db.feature_mean.fill(0.0f);
  db.feature_scale.fill(1.0f);
  for (int c = 0; c < o.clips; ++c) {
    const int start = c * o.frames_per_clip;
    db.clip_names.push_back("clip" + std::to_string(c));
    db.range_starts.push_back(start);
    db.range_stops.push_back(start + o.frames_per_clip);
    // Each clip has its own posture (clip 2 is bent far forward) and rhythm.
    float base[8], amp[8], phase[8];
    for (int j = 0; j < J; ++j) base[j] = 0.3f * (uni(rng) - 0.5f), amp[j] = 0.4f * uni(rng), phase[j] = 6.28f * uni(rng);
    if (c == 2) base[2] = 1.2f, base[4] = -0.8f;
    const float freq = 0.8f + 0.3f * c;
    float fb[feature::kDims], fa[feature::kDims], fp[feature::kDims];
    for (int d = 0; d < feature::kDims; ++d) fb[d] = uni(rng) - 0.5f, fa[d] = 0.5f * uni(rng), fp[d] = 6.28f * uni(rng);
    for (int i = 0; i < o.frames_per_clip; ++i) {
      const int f = start + i;
      const float t = i / db.fps, w = 6.2832f * freq * t;
      db.rotations[static_cast<size_t>(f) * J] = Quat::Identity();
      for (int j = 1; j < J; ++j)
        db.rotations[static_cast<size_t>(f) * J + j] = quat_from_angle_axis(base[j] + amp[j] * std::sin(w + phase[j]), Vec3::UnitX());
      db.hip_positions[f] = Vec3(0.02f * std::sin(w), 0.9f + 0.03f * std::sin(2 * w), 0);
      if (o.constant_root_motion) {
        db.root_velocities[f] = o.root_velocity;
        db.root_angular_velocities[f] = o.root_angular_velocity;
      } else {
        db.root_velocities[f] = Vec3(0, 0, 0.8f + 0.3f * c);
        db.root_angular_velocities[f] = Vec3(0, 0.2f * (c - 1), 0);
      }
      for (int d = 0; d < feature::kDims; ++d)
        db.features[static_cast<size_t>(f) * feature::kDims + d] = fb[d] + fa[d] * std::sin(0.5f * w * (1 + d % 3) + fp[d]);
      if (i >= o.frames_per_clip - 60) db.searchable[f] = 0;
    }
  }
  db.roles.hips = 1, db.roles.spine = 2, db.roles.head = 3;
  db.roles.left_upper_leg = 4, db.roles.left_foot = 5, db.roles.right_upper_leg = 6, db.roles.right_foot = 7;
  return db;
}

}  // namespace mmrl::test
