#include "shared/db/database_sources.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "shared/bvh/retarget.h"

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

namespace {

std::string source_name(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  while (!p.empty() && p.filename().empty()) p = p.parent_path();  // "dir/" -> "dir"
  std::error_code ec;
  return fs::is_directory(p, ec) ? p.filename().string() : p.stem().string();
}

std::string rig_summary(const Skeleton& s) {
  return std::to_string(s.size()) + "-joint rig rooted at '" + s.names[0] + "'";
}

}  // namespace

Database build_database_from_bvh(const std::vector<std::string>& paths, const ImportOptions& import_options,
                                 const DatabaseBuildOptions& options, const std::string& target_rig,
                                 std::vector<std::string>* log) {
  if (paths.empty()) throw std::runtime_error("no BVH files given");
  Motion motion;
  RoleMap roles;
  std::vector<ClipProvenance> provenance;
  bool have_target = false;
  if (!target_rig.empty()) {
    ImportedClip t = import_bvh_file(target_rig, import_options);
    motion.skeleton = t.skeleton;
    roles = t.roles;
    have_target = true;
  }
  // One retargeter per distinct source rig (cmu-mb has one per subject).
  std::vector<std::pair<Skeleton, Retargeter>> rigs;
  std::vector<std::string> names;
  for (const std::string& arg : paths) {
    const std::string source = source_name(arg);
    for (const std::string& path : expand_bvh_paths({arg})) {
      ImportedClip ic = import_bvh_file(path, import_options);
      ClipProvenance prov{source, ic.report.repairs};
      for (const std::string& w : ic.report.warnings) prov.notes.push_back("warning: " + w);
      if (!have_target) {
        motion.skeleton = ic.skeleton;
        roles = ic.roles;
        have_target = true;
      }
      if (!same_rig(ic.skeleton, motion.skeleton)) {
        auto it = std::find_if(rigs.begin(), rigs.end(), [&](const auto& r) { return same_rig(r.first, ic.skeleton); });
        if (it == rigs.end()) {
          try {
            rigs.emplace_back(ic.skeleton, Retargeter(ic.skeleton, ic.roles, motion.skeleton, roles));
          } catch (const std::invalid_argument& e) {
            throw std::runtime_error(path + ": " + e.what());
          }
          it = rigs.end() - 1;
        }
        char buf[200];
        std::snprintf(buf, sizeof buf, "retargeted from its %s (%d of %d target joints mapped, root scaled x%.3f)",
                      rig_summary(ic.skeleton).c_str(), it->second.mapped_joints(), motion.skeleton.size(),
                      it->second.scale());
        prov.notes.push_back(buf);
        ic.clip = it->second.retarget(ic.clip);
        ic.skeleton = motion.skeleton;
        ic.roles = roles;
      }
      // Clip names are file names; a name seen before gets a suffix.
      std::string name = ic.clip.name;
      for (int k = 2; std::find(names.begin(), names.end(), name) != names.end(); ++k) name = ic.clip.name + "~" + std::to_string(k);
      ic.clip.name = name;
      names.push_back(name);
      if (log && !prov.notes.empty())
        for (const std::string& n : prov.notes) log->push_back(source + "/" + name + ": " + n);
      provenance.push_back(std::move(prov));
      if (motion.clips.empty()) {
        motion.clips.push_back(std::move(ic.clip));
      } else {
        add_imported_clip(motion, roles, std::move(ic), path);
      }
    }
  }
  return build_database(motion, roles, options, &provenance);
}

}  // namespace mmrl
