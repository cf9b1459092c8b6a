#pragma once
// The database a run trains on: a file given with --db, or the default synthesized one
// (the same the web page builds: seed 1, 4 minutes, mirrored), cached as a file.
#include <string>

#include "shared/db/database.h"

namespace mmrl::tasks {

struct DefaultDatabase { uint64_t seed = 1; double minutes = 4.0; bool mirror = true; };

// db_file non-empty: load it. Else the default from cache_dir (file named by its parameters),
// built and saved there the first time. Empty cache_dir: build, no cache.
Database run_database(const std::string& db_file, const std::string& cache_dir, DefaultDatabase d = {});
std::string default_database_file(const std::string& cache_dir, DefaultDatabase d = {});

}  // namespace mmrl::tasks
