#pragma once
// Small BVH files for the importer tests: a synthesized walk (centimetres, Y up, 60 fps) written to a
// temporary folder, with faults or other rigs built into it by the tests.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "shared/anim/kinematics.h"
#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/db/database_sources.h"
#include "shared/db/database_stats.h"
#include "shared/synth/synthesizer.h"

namespace mmrl::test {

// 10 s of the synthesizer's "curves" clip: walking along curves, feet planted, ground at y = 0.
inline const BvhDocument& walk_document() {
  static const BvhDocument doc = [] {
    SynthOptions o;
    o.seed = 11;
    o.minutes = 1.2;
    o.clip_seconds = 10;
    for (SynthClip& c : synthesize_locomotion(o))
      if (c.name == "curves") return c.bvh;
    throw std::logic_error("no curves clip");
  }();
  return doc;
}

// One folder per process: ctest runs each test case in its own process, several at once.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mmrl_import_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes the document as a .bvh file (the importer reads it back from disk, as a user's file).
inline std::string write_file(const std::filesystem::path& dir, const std::string& stem, const BvhDocument& d) {
  const std::string path = (dir / (stem + ".bvh")).string();
  save_bvh_file(path, d);
  return path;
}

// Index of a joint's channel in a frame row.
inline int channel(const BvhDocument& d, const std::string& joint, BvhChannel c) {
  for (const BvhJoint& j : d.joints)
    if (j.name == joint)
      for (size_t k = 0; k < j.channels.size(); ++k)
        if (j.channels[k] == c) return j.channel_offset + static_cast<int>(k);
  throw std::logic_error("no channel on " + joint);
}
inline double& value(BvhDocument& d, int frame, int ch) { return d.data[static_cast<size_t>(frame) * d.channel_count + ch]; }

inline Database database_of(const std::string& path, ImportOptions io = {}) {
  DatabaseBuildOptions o;
  o.mirror = false;
  return build_database_from_bvh({path}, io, o);
}

inline std::vector<Vec3> world(const Skeleton& s, const Clip& c, int f) {
  std::vector<Vec3> p(s.size());
  std::vector<Quat> q(s.size());
  clip_world_pose(s, c, f, p.data(), q.data());
  return p;
}

inline bool mentions(const ImportReport& r, const std::string& what) {
  for (const std::string& n : r.repairs)
    if (n.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace mmrl::test
