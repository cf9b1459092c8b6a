#include "shared/db/database_sources.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace mmrl {

namespace {

bool same_hierarchy(const Skeleton& a, const Skeleton& b) { return a.names == b.names && a.parents == b.parents; }

}  // namespace

void add_imported_clip(Motion& motion, RoleMap& roles, ImportedClip&& imported, const std::string& source) {
  if (motion.clips.empty()) {
    motion.skeleton = imported.skeleton;
    roles = imported.roles;
  } else if (!same_hierarchy(motion.skeleton, imported.skeleton)) {
    throw std::runtime_error(source + ": its skeleton (" + std::to_string(imported.skeleton.size()) +
                             " joints) differs from the first clip's (" + std::to_string(motion.skeleton.size()) +
                             " joints); one database needs one skeleton");
  }
  motion.clips.push_back(std::move(imported.clip));
}

std::vector<std::string> expand_bvh_paths(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(p)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        if (e.is_regular_file() && ext == ".bvh") found.push_back(e.path().string());
      }
      std::sort(found.begin(), found.end());
      if (found.empty()) throw std::runtime_error("no .bvh files in directory '" + p + "'");
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      out.push_back(p);
    } else {
      throw std::runtime_error("no such file or directory: '" + p + "'");
    }
  }
  if (out.empty()) throw std::runtime_error("no BVH files given");
  return out;
}

Database build_database_from_bvh(const std::vector<std::string>& paths, const ImportOptions& import_options,
                                 const DatabaseBuildOptions& options) {
  Motion motion;
  RoleMap roles;
  for (const std::string& path : expand_bvh_paths(paths)) add_imported_clip(motion, roles, import_bvh_file(path, import_options), path);
  return build_database(motion, roles, options);
}

}  // namespace mmrl
