// build_database: clips -> simulation root + local pose + root motion + contacts + features.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/anim/kinematics.h"
#include "shared/anim/quat.h"
#include "shared/bvh/bvh_import.h"
#include "shared/db/contacts.h"
#include "shared/db/database.h"
#include "shared/db/database_payload.h"
#include "shared/db/simulation_root.h"

namespace mmrl {

namespace {

void check_skeleton(const Skeleton& s) {
  const int J = s.size();
  if (J == 0) throw std::invalid_argument("build_database: the skeleton has no joints");
  if (static_cast<int>(s.parents.size()) != J || static_cast<int>(s.offsets.size()) != J)
    throw std::invalid_argument("build_database: skeleton names/parents/offsets sizes differ");
  if (s.parents[0] != -1) throw std::invalid_argument("build_database: joint 0 must be the skeleton's root");
  for (int j = 1; j < J; ++j)
    if (s.parents[j] < 0 || s.parents[j] >= j)
      throw std::invalid_argument("build_database: joint " + s.names[j] +
                                  " must have a parent listed before it (one root only)");
}

void check_roles(const RoleMap& r, int J) {
  struct Need { int index; const char* name; };
  const Need need[] = {{r.hips, "hips"},           {r.left_upper_leg, "left_upper_leg"},
                       {r.left_foot, "left_foot"}, {r.right_upper_leg, "right_upper_leg"},
                       {r.right_foot, "right_foot"}};
  std::string missing;
  for (const Need& n : need)
    if (n.index < 0 || n.index >= J) missing += (missing.empty() ? "" : ", ") + std::string(n.name);
  if (!missing.empty()) throw std::invalid_argument("build_database: roles missing or out of range: " + missing);
  for (int RoleMap::*f : role_fields())
    if (r.*f >= J) throw std::invalid_argument("build_database: a role index is out of range");
}

void check_clip(const Clip& c, int J, float fps) {
  if (c.frames <= 0) throw std::invalid_argument("build_database: clip '" + c.name + "' has no frames");
  const size_t n = static_cast<size_t>(c.frames) * J;
  if (c.positions.size() != n || c.rotations.size() != n)
    throw std::invalid_argument("build_database: clip '" + c.name + "' has pose arrays of the wrong size for " +
                                std::to_string(c.frames) + " frames x " + std::to_string(J) + " joints");
  if (std::abs(c.fps - fps) > 1e-3f)
    throw std::invalid_argument("build_database: clip '" + c.name + "' is at " + std::to_string(c.fps) +
                                " fps, others at " + std::to_string(fps));
}

int shift(int role) { return role >= 0 ? role + 1 : -1; }

RoleMap shifted(const RoleMap& r) {
  RoleMap s;
  for (int RoleMap::*f : role_fields()) s.*f = shift(r.*f);
  return s;
}

FootPoints foot_points(const std::vector<Vec3>& P, int frames, int J, int foot, int toe) {
  FootPoints fp;
  fp.points.emplace_back(frames);
  for (int f = 0; f < frames; ++f) fp.points[0][f] = P[static_cast<size_t>(f) * J + foot];
  if (toe >= 0 && toe != foot) {
    fp.points.emplace_back(frames);
    for (int f = 0; f < frames; ++f) fp.points[1][f] = P[static_cast<size_t>(f) * J + toe];
  }
  return fp;
}

// Appends one clip: simulation root, local pose, root motion, contacts.
void append_clip(Database& db, const Skeleton& src, const RoleMap& roles, const Clip& clip,
                 const DatabaseBuildOptions& o, bool* running) {
  const int SJ = src.size(), J = SJ + 1, F = clip.frames;
  std::vector<Vec3> P(static_cast<size_t>(F) * SJ);
  std::vector<Quat> R(static_cast<size_t>(F) * SJ);
  for (int f = 0; f < F; ++f) clip_world_pose(src, clip, f, &P[static_cast<size_t>(f) * SJ], &R[static_cast<size_t>(f) * SJ]);

  SimulationRoot root = compute_simulation_root(P, R, F, SJ, roles, o.root_smoothing_seconds * clip.fps,
                                                o.facing_smoothing_seconds * clip.fps);
  const int start = db.frames;
  db.clip_names.push_back(clip.name);
  db.range_starts.push_back(start);
  db.range_stops.push_back(start + F);

  for (int f = 0; f < F; ++f) {
    const Quat& rr = root.rotations[f];
    const Quat inv = rr.conjugate();
    db.rotations.push_back(rr);
    db.rotations.push_back((inv * clip.rotation(f, 0, SJ)).normalized());
    for (int j = 1; j < SJ; ++j) db.rotations.push_back(clip.rotation(f, j, SJ));
    db.hip_positions.push_back(inv * (P[static_cast<size_t>(f) * SJ] - root.positions[f]));
    db.root_positions.push_back(root.positions[f]);
    db.root_rotations.push_back(rr);
  }
  // Forward differences so that integrating velocity * dt from frame f lands exactly on frame f+1.
  for (int f = 0; f < F; ++f) {
    if (F == 1) {
      db.root_velocities.push_back(Vec3::Zero());
      db.root_angular_velocities.push_back(Vec3::Zero());
      continue;
    }
    const int a = f + 1 < F ? f : F - 2;
    const Quat inv = root.rotations[a].conjugate();
    db.root_velocities.push_back(inv * (root.positions[a + 1] - root.positions[a]) * clip.fps);
    // The root turns about +Y only; its relative heading (atan2) stays precise for small steps,
    // unlike acos(w) in quat_log.
    db.root_angular_velocities.push_back(Vec3(0.0f, heading_of(inv * root.rotations[a + 1]) * clip.fps, 0.0f));
  }
  double path = 0;
  for (int f = 1; f < F; ++f) path += (root.positions[f] - root.positions[f - 1]).norm();
  const float mean_speed = F > 1 ? static_cast<float>(path * clip.fps / (F - 1)) : 0.0f;
  auto c = clip_contacts(foot_points(P, F, SJ, roles.left_foot, roles.left_toe),
                         foot_points(P, F, SJ, roles.right_foot, roles.right_toe), clip.fps, o.contact_height,
                         o.contact_speed, 2 * static_cast<int>(std::lround(0.5f * o.contact_filter_seconds * clip.fps)) + 1,
                         mean_speed, running);
  db.contacts.insert(db.contacts.end(), c.begin(), c.end());
  db.frames += F;
  (void)J;
}

// Mean per dim, one std per block (mean of its per-dim stds) / weight, over searchable frames
// (those a search compares against), or all frames when none is searchable.
void normalize_all(Database& db, const std::vector<float>& raw) {
  constexpr int D = feature::kDims;
  std::vector<int> rows;
  for (int f = 0; f < db.frames; ++f)
    if (db.searchable[f]) rows.push_back(f);
  if (rows.empty())
    for (int f = 0; f < db.frames; ++f) rows.push_back(f);
  const double n = static_cast<double>(rows.size());

  std::array<double, D> mean{}, var{};
  for (int f : rows)
    for (int d = 0; d < D; ++d) mean[d] += raw[static_cast<size_t>(f) * D + d];
  for (int d = 0; d < D; ++d) mean[d] /= n;
  for (int f : rows)
    for (int d = 0; d < D; ++d) {
      double x = raw[static_cast<size_t>(f) * D + d] - mean[d];
      var[d] += x * x;
    }
  for (int b = 0; b < 7; ++b) {
    const feature::Block& blk = feature::kBlocks[b];
    double std_sum = 0;
    for (int d = blk.begin; d < blk.begin + blk.dims; ++d) std_sum += std::sqrt(var[d] / n);
    double block_std = std_sum / blk.dims;
    if (!(block_std > 1e-8)) block_std = 1.0;  // constant block: leave it unscaled rather than divide by 0
    for (int d = blk.begin; d < blk.begin + blk.dims; ++d) {
      db.feature_mean[d] = static_cast<float>(mean[d]);
      db.feature_scale[d] = static_cast<float>(block_std / db.block_weights[b]);
    }
  }
  db.features = raw;
  for (int f = 0; f < db.frames; ++f) normalize_features(db, &db.features[static_cast<size_t>(f) * D]);
  db.feature_min.assign(D, std::numeric_limits<float>::infinity());
  db.feature_max.assign(D, -std::numeric_limits<float>::infinity());
  for (int f : rows)
    for (int d = 0; d < D; ++d) {
      float v = db.features[static_cast<size_t>(f) * D + d];
      db.feature_min[d] = std::min(db.feature_min[d], v);
      db.feature_max[d] = std::max(db.feature_max[d], v);
    }
}

}  // namespace

Database build_database(const Motion& motion, const RoleMap& roles, const DatabaseBuildOptions& options,
                        const std::vector<ClipProvenance>* provenance) {
  const Skeleton& src = motion.skeleton;
  check_skeleton(src);
  const int SJ = src.size();
  check_roles(roles, SJ);
  if (motion.clips.empty()) throw std::invalid_argument("build_database: no clips");
  const float fps = motion.clips[0].fps;
  if (!(fps > 0.0f)) throw std::invalid_argument("build_database: clip fps must be positive");
  for (const Clip& c : motion.clips) check_clip(c, SJ, fps);
  if (provenance && provenance->size() != motion.clips.size())
    throw std::invalid_argument("build_database: provenance has " + std::to_string(provenance->size()) +
                                " entries for " + std::to_string(motion.clips.size()) + " clips");
  for (float w : options.block_weights)
    if (!(w > 0.0f) || !std::isfinite(w)) throw std::invalid_argument("build_database: block weights must be > 0");

  Database db;
  db.fps = fps;
  db.block_weights = options.block_weights;
  db.skeleton.names.push_back("root");
  db.skeleton.parents.push_back(-1);
  db.skeleton.offsets.push_back(Vec3::Zero());
  for (int j = 0; j < SJ; ++j) {
    db.skeleton.names.push_back(src.names[j]);
    db.skeleton.parents.push_back(src.parents[j] + 1);  // source root (-1) -> the simulation root (0)
    db.skeleton.offsets.push_back(src.offsets[j]);
  }
  db.roles = shifted(roles);

  size_t total = 0;
  for (const Clip& c : motion.clips) total += static_cast<size_t>(c.frames) * (options.mirror ? 2 : 1);
  db.rotations.reserve(total * (SJ + 1));
  std::vector<char> running;  // per appended clip: its contacts needed the running criterion (contacts.h)
  bool r = false;
  for (const Clip& c : motion.clips) append_clip(db, src, roles, c, options, &r), running.push_back(r);
  if (options.mirror)
    for (const Clip& c : motion.clips) {
      Clip m = mirror_clip(src, c);
      m.name = c.name + "_mirror";
      append_clip(db, src, roles, m, options, &r);
      running.push_back(r);
    }

  if (provenance) {
    db.provenance = *provenance;
    if (options.mirror) db.provenance.insert(db.provenance.end(), provenance->begin(), provenance->end());
    for (size_t c = 0; c < running.size(); ++c)
      if (running[c]) db.provenance[c].notes.push_back("contacts: short running stances, found by horizontal foot speed");
  }

  db.searchable.assign(db.frames, 0);
  const int ahead = feature::kTrajectoryOffsets[2];
  for (size_t c = 0; c < db.clip_names.size(); ++c)
    for (int f = db.range_starts[c]; f < db.range_stops[c]; ++f) db.searchable[f] = f + ahead < db.range_stops[c];

  std::vector<float> raw(static_cast<size_t>(db.frames) * feature::kDims);
  for (int f = 0; f < db.frames; ++f) compute_raw_features(db, f, &raw[static_cast<size_t>(f) * feature::kDims]);
  normalize_all(db, raw);
  db.id = database_content_hash(db);
  return db;
}

}  // namespace mmrl
