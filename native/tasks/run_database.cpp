#include "native/tasks/run_database.h"

#include <cstdio>
#include <filesystem>

#include "shared/db/database_sources.h"

namespace mmrl::tasks {

std::string default_database_file(const std::string& cache_dir, DefaultDatabase d) {
  char name[128];
  std::snprintf(name, sizeof name, "synth_seed%llu_%gmin%s.mmrldb", static_cast<unsigned long long>(d.seed), d.minutes,
                d.mirror ? "_mirror" : "");
  return (std::filesystem::path(cache_dir) / name).string();
}

Database run_database(const std::string& db_file, const std::string& cache_dir, DefaultDatabase d) {
  if (!db_file.empty()) return load_database(db_file);
  const std::string cache_path = cache_dir.empty() ? "" : default_database_file(cache_dir, d);
  if (!cache_path.empty() && std::filesystem::exists(cache_path)) {
    try {
      return load_database(cache_path);
    } catch (const std::exception&) {
      // stale or torn cache: rebuilt below
    }
  }
  Database db = build_default_database(d.seed, d.minutes, d.mirror);
  if (!cache_path.empty()) {
    const auto parent = std::filesystem::path(cache_path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    save_database(cache_path, db);
  }
  return db;
}

}  // namespace mmrl::tasks
