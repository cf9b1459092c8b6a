#pragma once
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/bvh_document.h"
#include "shared/bvh/role_map.h"

namespace mmrl {

enum class UpAxis { Auto, Y, Z };

struct ImportOptions {
  double scale = 0.0;          // file units -> metres; 0 = infer from leg length (or cm/CMU-unit heuristics)
  UpAxis up = UpAxis::Auto;    // Z-up files are turned Y-up
  double target_fps = 60.0;    // resampled with slerp (rotations) and lerp (positions)
  bool remove_reference_pose = true;  // drop an added T-pose / reference first frame
  bool remove_broken_frames = true;   // all-zero rows, frozen starts
  bool repair_motion = true;   // pops, root teleports, corrupt root heights, pose jumps (motion_repair.h)
  bool ground = true;          // put a clip whose floor is off by more than ground_tolerance on y = 0
  double ground_tolerance = 0.10;  // metres (real takes stand their toe joints 0-5 cm up)
  std::string role_map_json;   // optional role override (see role_map.h)
};

struct ImportReport {
  double scale = 1.0;
  UpAxis up = UpAxis::Y;
  int frames_in = 0, frames_out = 0;
  int dropped_reference = 0, dropped_broken = 0;  // broken = all-zero / frozen frames cut from the ends
  int root_jumps = 0, frames_interpolated = 0, frames_cut = 0;  // motion repairs (file frames)
  double ground_shift = 0;     // metres added to every height (0 when the floor was where it should be)
  std::vector<std::string> repairs;   // what was cut or repaired, one line each, with file frame numbers
  std::vector<std::string> warnings;  // what is still wrong or was assumed
};

struct ImportedClip {
  Skeleton skeleton;  // End Sites removed, metres, Y up
  RoleMap roles;
  Clip clip;          // at target_fps
  ImportReport report;
};

// Order: broken/reference frames are cut at the file's rate (all-zero frames inside the clip are
// interpolated), then units and axes are converted, implausible motion is repaired (motion_repair.h), the
// clip is put on the ground, and it is resampled. A foot without a toe joint that ends in an End Site keeps
// that End Site as a joint (its toe role): the tip is a contact point. Every change is listed in repairs.
// target_fps = 0 keeps the file's rate. Throws BvhError / std::invalid_argument with the clip name.
ImportedClip import_bvh(const BvhDocument& doc, const std::string& name, const ImportOptions& options = {});
ImportedClip import_bvh_file(const std::string& path, const ImportOptions& options = {});

// Left/right mirror (augmentation): swaps joints whose names differ by a left/right marker and
// reflects across the character's sagittal (YZ) plane. Returns a clip on the same skeleton.
Clip mirror_clip(const Skeleton& skeleton, const Clip& clip);
// Index of each joint's mirror partner (itself when unpaired).
std::vector<int> mirror_map(const Skeleton& skeleton);
// How far the rest skeleton is from left/right symmetric: largest |reflect(offset[partner]) - offset| (skeleton
// units); infinity when partners hang off non-partner parents. Mirroring assumes ~0; callers warn otherwise.
float mirror_asymmetry(const Skeleton& skeleton);

}  // namespace mmrl
