#include "shared/db/simulation_root.h"

#include <cmath>

#include "shared/anim/quat.h"
#include "shared/db/smoothing.h"

namespace mmrl {

// Facing of one frame on the ground plane: (left hip - right hip) x up points forward
// (+X is the character's left, +Z its forward). Falls back to the hips' own +Z.
static Vec3 frame_facing(const Vec3* P, const Quat* R, const RoleMap& roles) {
  Vec3 axis = P[roles.left_upper_leg] - P[roles.right_upper_leg];
  Vec3 f = axis.cross(Vec3::UnitY());
  f.y() = 0.0f;
  if (f.norm() < 1e-6f) {
    f = R[roles.hips] * Vec3::UnitZ();
    f.y() = 0.0f;
  }
  if (f.norm() < 1e-6f) f = Vec3::UnitZ();
  return f.normalized();
}

SimulationRoot compute_simulation_root(const std::vector<Vec3>& world_positions,
                                       const std::vector<Quat>& world_rotations, int frames, int joints,
                                       const RoleMap& roles, float position_sigma_frames,
                                       float facing_sigma_frames) {
  std::vector<Vec3> pos(frames), dir(frames);
  for (int f = 0; f < frames; ++f) {
    const Vec3* P = &world_positions[static_cast<size_t>(f) * joints];
    const Quat* R = &world_rotations[static_cast<size_t>(f) * joints];
    pos[f] = Vec3(P[roles.hips].x(), 0.0f, P[roles.hips].z());
    dir[f] = frame_facing(P, R, roles);
  }
  std::vector<Vec3> spos = smooth_series(pos, position_sigma_frames);
  std::vector<Vec3> sdir = smooth_series(dir, facing_sigma_frames);

  SimulationRoot root;
  root.positions.resize(frames);
  root.rotations.resize(frames);
  for (int f = 0; f < frames; ++f) {
    root.positions[f] = Vec3(spos[f].x(), 0.0f, spos[f].z());
    Vec3 d(sdir[f].x(), 0.0f, sdir[f].z());
    if (d.norm() < 1e-4f) d = dir[f];  // smoothing cancelled out (spinning fast): keep the raw facing
    root.rotations[f] = quat_from_heading(std::atan2(d.x(), d.z()));
  }
  return root;
}

}  // namespace mmrl
