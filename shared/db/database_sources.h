#pragma once
// Where databases come from, shared by the CLI, the tests and the WASM build.
#include <cstdint>
#include <string>
#include <vector>

#include "shared/bvh/bvh_import.h"
#include "shared/db/database.h"

namespace mmrl {

// The default data: synthesized locomotion (seed, minutes) -> import -> build.
Database build_default_database(uint64_t seed, double minutes, bool mirror);

// Real BVH: files, or directories (their *.bvh, sorted by name). All must share one skeleton
// (same joint names and parents); the first file's offsets and roles are used.
Database build_database_from_bvh(const std::vector<std::string>& paths, const ImportOptions& import_options = {},
                                 const DatabaseBuildOptions& options = {});

// The .bvh files named by paths (directories expanded, sorted); throws when a path does not exist or none is found.
std::vector<std::string> expand_bvh_paths(const std::vector<std::string>& paths);

}  // namespace mmrl
