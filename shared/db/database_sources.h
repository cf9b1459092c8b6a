#pragma once
// Where databases come from, shared by the CLI, the tests and the WASM build.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/bvh/bvh_import.h"
#include "shared/db/database.h"
#include "shared/synth/synthesizer.h"

namespace mmrl {

// Appends an imported clip to a motion (the first one sets the skeleton and roles); throws when
// its skeleton's joint names/parents differ from the motion's. `source` names it in the message.
void add_imported_clip(Motion& motion, RoleMap& roles, ImportedClip&& imported, const std::string& source);

// The default data: synthesized locomotion (seed, minutes) -> import -> build.
// Inline on purpose: mmrl_db links only mmrl_bvh (shared/CMakeLists.txt), so the call into
// mmrl_synth is compiled into the caller, whose link line has mmrl_synth after its objects.
inline Database build_default_database(uint64_t seed, double minutes, bool mirror) {
  if (!(minutes > 0.0)) throw std::invalid_argument("build_default_database: minutes must be > 0");
  SynthOptions so;
  so.seed = seed;
  so.minutes = minutes;
  Motion motion;
  RoleMap roles;
  std::vector<ClipProvenance> provenance;
  for (SynthClip& c : synthesize_locomotion(so)) {
    ImportOptions io;
    io.scale = 1.0 / kSynthBvhScale;  // known units: no need to infer them
    ImportedClip ic = import_bvh(c.bvh, c.name, io);
    provenance.push_back({"synth", ic.report.repairs});
    add_imported_clip(motion, roles, std::move(ic), c.name);
  }
  DatabaseBuildOptions options;
  options.mirror = mirror;
  return build_database(motion, roles, options, &provenance);
}

// Real BVH from one or more sources: each path is a file or a directory (its *.bvh, sorted by name) and
// names the source of its clips (its file or folder name). Clips whose rig differs from the target rig
// (the first file's, or `target_rig`: a BVH file whose skeleton and roles are used) are retargeted onto it
// (retarget.h): one database, one skeleton. `log`, when given, gets one line per repaired, retargeted or
// suspicious clip.
Database build_database_from_bvh(const std::vector<std::string>& paths, const ImportOptions& import_options = {},
                                 const DatabaseBuildOptions& options = {}, const std::string& target_rig = {},
                                 std::vector<std::string>* log = nullptr);

// The .bvh files named by paths (directories expanded, sorted); throws when a path does not exist or none is found.
std::vector<std::string> expand_bvh_paths(const std::vector<std::string>& paths);

}  // namespace mmrl
