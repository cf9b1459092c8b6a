#pragma once
// The motion database: every frame of every clip at 60 fps, with a "simulation root"
// (hips projected to the ground, smoothed; facing smoothed) prepended as joint 0 in the
// style of Holden's code, so joint 1 (hips) is local to the root and root motion is explicit.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/role_map.h"
#include "shared/db/features.h"

namespace mmrl {

// Where a clip came from and what the importer did to it (descriptive: not part of the database id).
struct ClipProvenance {
  std::string source;              // the --bvh folder or file it was read from ("synth" for the synthesizer)
  std::vector<std::string> notes;  // repairs, cuts, retargeting, warnings, in the order they happened
};

struct Database {
  float fps = 60.0f;
  Skeleton skeleton;   // joint 0 = "root" (simulation bone), then the source skeleton
  RoleMap roles;       // indices into `skeleton` (so already shifted by one)

  int frames = 0;
  std::vector<std::string> clip_names;
  std::vector<int> range_starts, range_stops;  // clip c owns frames [start, stop)

  // Local pose. Joint 0 holds the root's world transform, joint 1 the hips relative to it.
  // Only the hips translation varies per frame; others use skeleton.offsets.
  std::vector<Quat> rotations;        // frames * joints
  std::vector<Vec3> hip_positions;    // frames, hips local to the root
  std::vector<Vec3> root_positions;   // frames, world (y = 0)
  std::vector<Quat> root_rotations;   // frames, world, heading only

  // Root motion per frame in the root's local frame: what the matcher integrates.
  std::vector<Vec3> root_velocities;          // m/s, local
  std::vector<Vec3> root_angular_velocities;  // rad/s, local

  std::vector<std::array<uint8_t, 2>> contacts;  // left, right foot on the ground

  // Features, normalized: features[f*27 + d] = (raw - mean[d]) / scale[d].
  std::vector<float> features;
  std::array<float, feature::kDims> feature_mean{};
  std::array<float, feature::kDims> feature_scale{};    // block std / block weight
  std::array<float, 7> block_weights{};                 // per feature::kBlocks
  std::vector<float> feature_min, feature_max;          // 27 each, normalized range (for clamping actions)

  // Frames a search may return: the +60 frame look-ahead stays inside the clip.
  std::vector<uint8_t> searchable;

  uint64_t id = 0;  // content hash: policies are tied to the database they were trained on

  // Per clip (same order as clip_names), or empty when unknown. Stored in the file's annex, outside the id,
  // with the optional roles past the first kFeatureRoleCount: neither changes what a policy sees.
  std::vector<ClipProvenance> provenance;

  int joints() const { return skeleton.size(); }
  int clip_of(int frame) const;
  const float* feature(int f) const { return &features[static_cast<size_t>(f) * feature::kDims]; }
  const Quat& rotation(int f, int j) const { return rotations[static_cast<size_t>(f) * joints() + j]; }
  size_t bytes() const;  // memory held by the arrays
};

struct DatabaseBuildOptions {
  bool mirror = true;  // add left/right mirrored copies of every clip
  std::array<float, 7> block_weights{1, 1, 1, 1, 1, 1, 1};
  float root_smoothing_seconds = 0.25f;  // Gaussian smoothing of the projected root
  float facing_smoothing_seconds = 0.5f; // Gaussian smoothing of the facing (removes the pelvis' stride sway)
  float contact_height = 0.08f;          // m above the lowest foot height
  float contact_speed = 0.25f;           // m/s
  float contact_filter_seconds = 0.15f;  // median filter over the labels (removes mocap-jitter flicker)
};

// Builds from imported/synthesized motion (all clips on one skeleton with roles). `provenance`, when given,
// has one entry per clip of `motion`; mirrored copies share their original's.
Database build_database(const Motion& motion, const RoleMap& roles, const DatabaseBuildOptions& options = {},
                        const std::vector<ClipProvenance>* provenance = nullptr);

// Raw (unnormalized) 27-d feature of frame f, computed from the pose data (used by build and tests).
void compute_raw_features(const Database& db, int f, float* out27);
// Normalize / denormalize in place with the database's mean and scale.
void normalize_features(const Database& db, float* v27);
void denormalize_features(const Database& db, float* v27);

// Versioned binary file: magic "MMRLDB", version, sizes, payload, checksum, then (version 2) the annex and its
// checksum. Throws on any mismatch. Version 1 files (no annex) still load.
std::vector<uint8_t> serialize_database(const Database& db);
Database deserialize_database(const uint8_t* bytes, size_t size);
void save_database(const std::string& path, const Database& db);
Database load_database(const std::string& path);

}  // namespace mmrl
