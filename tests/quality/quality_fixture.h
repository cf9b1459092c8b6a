#pragma once
// Hand-built played frames with known answers for the motion-quality meter: a six-joint database
// (root, hips, left ankle and toe, right ankle and toe) whose contact labels and clips the test
// chooses, and a pose the test places frame by frame. The meter reads only labels, clips and hip
// band from the database; the joints it measures are the ones given.
#include <vector>

#include "shared/db/database.h"
#include "shared/quality/motion_quality.h"

namespace mmrl::test {

constexpr int kHips = 1, kLeftAnkle = 2, kLeftToe = 3, kRightAnkle = 4, kRightToe = 5;

// `frames` frames at 60 fps in clips of `clip_frames` frames; both feet planted everywhere; hips
// between 0.8 and 1.0 m.
inline Database labelled_db(int frames = 200, int clip_frames = 100) {
  Database db;
  db.fps = 60.0f;
  db.skeleton.names = {"root", "hips", "l_ankle", "l_toe", "r_ankle", "r_toe"};
  db.skeleton.parents = {-1, 0, 1, 2, 1, 4};
  db.skeleton.offsets.assign(6, Vec3::Zero());
  db.roles.hips = kHips;
  db.roles.left_foot = kLeftAnkle, db.roles.left_toe = kLeftToe;
  db.roles.right_foot = kRightAnkle, db.roles.right_toe = kRightToe;
  db.frames = frames;
  for (int s = 0; s < frames; s += clip_frames) {
    db.clip_names.push_back("clip" + std::to_string(s / clip_frames));
    db.range_starts.push_back(s);
    db.range_stops.push_back(std::min(frames, s + clip_frames));
  }
  db.contacts.assign(frames, {1, 1});
  db.hip_positions.assign(frames, Vec3(0.0f, 0.9f, 0.0f));
  db.hip_positions[0].y() = 0.8f;
  db.hip_positions[1].y() = 1.0f;
  return db;
}

// A standing pose at `root` (world), turned by `yaw` about +Y, feet 0.1 m either side.
struct Pose {
  Vec3 root = Vec3::Zero();
  float yaw = 0.0f;
  Vec3 local[6] = {Vec3::Zero(),          Vec3(0, 0.9f, 0),       Vec3(0.1f, 0.08f, 0),
                   Vec3(0.1f, 0.02f, 0.15f), Vec3(-0.1f, 0.08f, 0), Vec3(-0.1f, 0.02f, 0.15f)};
  Vec3 world[6];

  Quat rotation() const { return Quat(Eigen::AngleAxisf(yaw, Vec3::UnitY())); }
  PlayedFrame played(int frame) {
    const Quat q = rotation();
    for (int j = 0; j < 6; ++j) world[j] = root + q * local[j];
    return PlayedFrame{frame, world, q};
  }
};

}  // namespace mmrl::test
