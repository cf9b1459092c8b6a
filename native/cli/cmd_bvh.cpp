// `mmrl bvh reduce`: drop joints and frames from a BVH file, keeping the rest as written (curating data).
// `mmrl bvh check`: import BVH files and print what the importer found and repaired in each.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "native/cli/commands.h"
#include "shared/bvh/bvh_edit.h"
#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/bvh/ground.h"
#include "shared/bvh/motion_repair.h"
#include "shared/db/database_sources.h"

namespace {

struct ReduceArgs {
  std::string in, out;
  int every = 1;
  std::vector<std::string> drop;
};

void run_reduce(const ReduceArgs& a) {
  mmrl::BvhDocument doc = mmrl::load_bvh_file(a.in);
  const int frames_in = doc.frames, joints_in = static_cast<int>(doc.joints.size());
  if (!a.drop.empty()) doc = mmrl::bvh_drop_joints(doc, a.drop);
  if (a.every > 1) doc = mmrl::bvh_keep_every(doc, a.every);
  mmrl::save_bvh_file(a.out, doc);
  std::printf("%s: %d -> %d frames, %d -> %zu joints and End Sites, %.4g s per frame\n", a.out.c_str(), frames_in,
              doc.frames, joints_in, doc.joints.size(), doc.frame_time);
}

int run_check(const std::vector<std::string>& paths) {
  int failed = 0;
  for (const std::string& path : mmrl::expand_bvh_paths(paths)) {
    try {
      const mmrl::ImportedClip ic = mmrl::import_bvh_file(path);
      const mmrl::ImportReport& r = ic.report;
      const mmrl::MotionSpeeds peak = mmrl::peak_speeds(ic.skeleton, ic.clip);
      std::printf("%s: %d -> %d frames at %.0f fps, %d joints, scale %.6g, %s up, roles %s, floor at %+.3f m; "
                  "peak root %.1f m/s (frame %d), joints %.1f m/s relative to it (frame %d)\n",
                  path.c_str(), r.frames_in, r.frames_out, ic.clip.fps, ic.skeleton.size(), r.scale,
                  r.up == mmrl::UpAxis::Z ? "Z" : "Y", ic.roles.complete() ? "complete" : ("missing " + ic.roles.missing()).c_str(),
                  mmrl::estimate_ground(ic.skeleton, ic.roles, ic.clip), peak.root, peak.root_frame, peak.joint,
                  peak.joint_frame);
      for (const std::string& n : r.repairs) std::printf("  repaired: %s\n", n.c_str());
      for (const std::string& w : r.warnings) std::printf("  warning:  %s\n", w.c_str());
    } catch (const std::exception& e) {
      std::printf("%s: REFUSED: %s\n", path.c_str(), e.what());
      ++failed;
    }
  }
  return failed;
}

mmrl::cli::Registrar reg("bvh", [](CLI::App& app) {
  auto* bvh = app.add_subcommand("bvh", "Edit or check BVH files");
  bvh->require_subcommand(1);

  auto a = std::make_shared<ReduceArgs>();
  auto* reduce = bvh->add_subcommand("reduce", "Drop joints and frames from a BVH file (other values kept as written)");
  reduce->add_option("in", a->in, "Input BVH file")->required();
  reduce->add_option("out", a->out, "Output BVH file")->required();
  reduce->add_option("--every", a->every, "Keep every k-th frame")->check(CLI::Range(1, 1000));
  reduce->add_option("--drop", a->drop, "Joints to remove with everything below them");
  reduce->callback([a] { run_reduce(*a); });

  auto paths = std::make_shared<std::vector<std::string>>();
  auto* check = bvh->add_subcommand("check", "Import BVH files and print what was found and repaired in each");
  check->add_option("paths", *paths, "BVH files or folders")->required()->expected(1, -1);
  check->callback([paths] {
    if (int failed = run_check(*paths)) throw std::runtime_error(std::to_string(failed) + " file(s) refused");
  });
});

}  // namespace
