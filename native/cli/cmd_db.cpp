// `mmrl db build`: make a database file from the synthesizer or BVH files.
// `mmrl db info`: print its size, feature ranges, contacts, the foot-skating figure, figures per source
// and, per clip, what the importer repaired and what still looks wrong.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "shared/db/database_check.h"
#include "shared/db/database_sources.h"
#include "shared/db/database_stats.h"
#include "shared/db/rest.h"
#include "shared/db/source_stats.h"
#include "shared/io/atomic_file.h"

namespace {

struct BuildArgs {
  std::string out;
  bool synth = false;
  uint64_t seed = 1;
  double minutes = 10.0;
  std::vector<std::string> bvh;
  double scale = 0.0;
  std::string roles;
  std::string target;
  bool no_mirror = false;
};

// --roles takes the JSON object itself or a file holding it.
std::string roles_json(const std::string& arg) {
  if (arg.empty()) return arg;
  const size_t first = arg.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && arg[first] == '{') return arg;
  std::ifstream in(arg);
  if (!in) throw std::runtime_error("--roles: '" + arg + "' is neither a JSON object nor a readable file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void print_summary(const mmrl::Database& db) {
  const mmrl::DatabaseStats s = mmrl::compute_database_stats(db);
  std::printf("frames      %d (searchable %d), %.1f s at %.0f fps\n", s.frames, s.searchable, s.frames / db.fps, db.fps);
  std::printf("clips       %d\n", s.clips);
  std::printf("joints      %d (joint 0 = simulation root)\n", s.joints);
  std::printf("id          %016llx\n", static_cast<unsigned long long>(db.id));
  std::printf("memory      %zu bytes (%.2f MB), %.0f bytes per frame\n", s.bytes, s.bytes / 1048576.0, s.bytes_per_frame);
  std::printf("contacts    left %.1f%%, right %.1f%% of frames\n", 100 * s.contact_ratio[0], 100 * s.contact_ratio[1]);
  std::printf("foot skate  mean foot speed during contact: %.3f cm/frame, %.4f m/s (%d foot-frames)\n",
              s.contact_foot_cm_per_frame, s.contact_foot_speed, s.contact_samples);
  const mmrl::RestStats rest = mmrl::compute_rest_stats(db);
  std::printf("at rest     %d frames below %.1f m/s (%.1f%%), %d searchable; longest stretch %.2f s (%s)\n", rest.frames,
              mmrl::kRestSpeed, 100.0 * rest.frames / std::max(1, s.frames), rest.searchable, rest.longest / db.fps,
              rest.longest_clip.empty() ? "-" : rest.longest_clip.c_str());
  std::printf("            %d clips end at rest, %.2f-%.2f s after coming to rest\n", rest.clips_ending, rest.end_rest_min,
              rest.end_rest_max);
  std::printf("features (raw, per block over all frames):\n");
  std::printf("  %-22s %10s %10s %10s %10s\n", "block", "min", "max", "mean", "weight");
  for (size_t b = 0; b < s.blocks.size(); ++b)
    std::printf("  %-22s %10.4f %10.4f %10.4f %10.3f\n", s.blocks[b].name.c_str(), s.blocks[b].raw_min,
                s.blocks[b].raw_max, s.blocks[b].raw_mean, db.block_weights[b]);
}

void print_sources(const mmrl::Database& db) {
  const std::vector<mmrl::SourceStats> sources = mmrl::compute_source_stats(db);
  std::printf("sources (mirrored copies included):\n");
  std::printf("  %-14s %5s %7s %15s %22s %15s\n", "source", "clips", "frames", "contacts L/R %", "skate cm/frame (m/s)",
              "speed mean/max");
  for (const mmrl::SourceStats& s : sources)
    std::printf("  %-14s %5d %7d %7.1f / %5.1f %9.3f (%.4f) %8.2f / %4.1f\n", s.source.c_str(), s.clips, s.frames,
                100 * s.contact_ratio[0], 100 * s.contact_ratio[1], s.contact_foot_cm_per_frame, s.contact_foot_speed,
                s.mean_speed, s.max_speed);
  std::printf("  speed coverage, %% of frames per root speed (m/s):\n  %-14s", "");
  for (size_t b = 0; b < mmrl::kSpeedBins.size(); ++b)
    std::printf(b + 1 < mmrl::kSpeedBins.size() ? " %4.2f-%-4.2f" : " %4.2f+    ", mmrl::kSpeedBins[b],
                b + 1 < mmrl::kSpeedBins.size() ? mmrl::kSpeedBins[b + 1] : 0.0f);
  std::printf("\n");
  for (const mmrl::SourceStats& s : sources) {
    std::printf("  %-14s", s.source.c_str());
    for (double x : s.speed_share) std::printf(" %9.1f", 100 * x);
    std::printf("\n");
  }
  std::printf("  turning coverage, %% of searchable frames per heading change over the next second (deg, left | right):\n  %-14s",
              "");
  for (size_t b = 0; b < mmrl::kTurnBins.size(); ++b)
    std::printf(b + 1 < mmrl::kTurnBins.size() ? " %3.0f-%-3.0f" : " %3.0f+   ", mmrl::kTurnBins[b],
                b + 1 < mmrl::kTurnBins.size() ? mmrl::kTurnBins[b + 1] : 0.0f);
  std::printf("\n");
  for (const mmrl::SourceStats& s : sources) {
    std::printf("  %-14s", s.source.c_str());
    for (size_t b = 0; b < mmrl::kTurnBins.size(); ++b) std::printf(" %4.1f|%-4.1f", 100 * s.turn_left[b], 100 * s.turn_right[b]);
    std::printf("\n");
  }
}

// Clips whose contacts or speeds are unlike a person's (what `db build` warns about).
int print_clip_problems(const mmrl::Database& db, const char* prefix) {
  int n = 0;
  for (size_t c = 0; c < db.clip_names.size(); ++c)
    for (const std::string& p : mmrl::check_clip(db, static_cast<int>(c)).problems) {
      std::printf("%s%s: %s\n", prefix, db.clip_names[c].c_str(), p.c_str());
      ++n;
    }
  return n;
}

void run_build(const BuildArgs& a) {
  if (a.synth == !a.bvh.empty()) throw std::invalid_argument("db build: give exactly one of --synth or --bvh");
  mmrl::io::check_writable(a.out);  // before the build, not after it
  const auto t0 = std::chrono::steady_clock::now();
  mmrl::Database db;
  std::vector<std::string> log;
  if (a.synth) {
    if (a.scale != 0.0 || !a.roles.empty()) throw std::invalid_argument("db build: --scale/--roles apply to --bvh only");
    db = mmrl::build_default_database(a.seed, a.minutes, !a.no_mirror);
  } else {
    mmrl::ImportOptions io;
    io.scale = a.scale;
    io.role_map_json = roles_json(a.roles);
    mmrl::DatabaseBuildOptions o;
    o.mirror = !a.no_mirror;
    db = mmrl::build_database_from_bvh(a.bvh, io, o, a.target, &log);
  }
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // A database no task can use is refused here, not at train or eval time.
  try {
    for (const std::string& w : mmrl::check_database_usable(db)) std::fprintf(stderr, "db build: warning: %s\n", w.c_str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("db build: ") + e.what() + "; nothing written to " + a.out);
  }
  mmrl::save_database(a.out, db);
  for (const std::string& line : log) std::printf("import      %s\n", line.c_str());
  print_clip_problems(db, "warning     ");
  std::printf("wrote %s (%llu bytes on disk) in %.2f s\n", a.out.c_str(),
              static_cast<unsigned long long>(std::filesystem::file_size(a.out)), build_s);
  print_summary(db);
  print_sources(db);
}

void run_info(const std::string& path) {
  mmrl::Database db = mmrl::load_database(path);
  std::printf("file        %s (%llu bytes on disk)\n", path.c_str(),
              static_cast<unsigned long long>(std::filesystem::file_size(path)));
  print_summary(db);
  print_sources(db);
  std::printf("clip list (contacts L/R, root speed mean and peak, peak foot speed, heading change):\n");
  for (size_t c = 0; c < db.clip_names.size(); ++c) {
    const int ci = static_cast<int>(c);
    const mmrl::ClipCheck k = mmrl::check_clip(db, ci);
    const std::string source = c < db.provenance.size() ? db.provenance[c].source + "/" : std::string();
    std::printf("  %-32s frames [%d, %d)  %3.0f/%3.0f%%  %.2f / %.1f m/s  feet %.1f m/s  heading %+.0f deg\n",
                (source + db.clip_names[c]).c_str(), db.range_starts[c], db.range_stops[c], 100 * k.contact_ratio[0],
                100 * k.contact_ratio[1], k.mean_speed, k.peak_root_speed, k.peak_foot_speed,
                mmrl::clip_heading_change(db, ci) * 180.0 / M_PI);
    if (c < db.provenance.size())
      for (const std::string& n : db.provenance[c].notes) std::printf("      import: %s\n", n.c_str());
    for (const std::string& p : k.problems) std::printf("      CHECK:  %s\n", p.c_str());
  }
}

mmrl::cli::Registrar reg("db", [](CLI::App& app) {
  auto* db = app.add_subcommand("db", "Build or inspect a motion database file");
  db->require_subcommand(1);

  auto args = std::make_shared<BuildArgs>();
  auto* build = db->add_subcommand("build", "Build a database from synthesized motion or BVH files");
  build->add_option("--out", args->out, "Output database file")->required();
  auto* synth = build->add_flag("--synth", args->synth, "Use the procedural locomotion synthesizer");
  build->add_option("--seed", args->seed, "Synthesizer seed")->needs(synth)->check(mmrl::cli::any_seed());
  build->add_option("--minutes", args->minutes, "Synthesized minutes (before mirroring)")->needs(synth)->check(mmrl::cli::in_range<double>(0.05, 600.0));
  auto* bvh = build->add_option("--bvh", args->bvh, "BVH files or directories of them")->expected(1, -1);
  build->add_option("--scale", args->scale, "File units -> metres (default: inferred)")->needs(bvh)->check(mmrl::cli::in_range<double>(0.0, 1e6));
  build->add_option("--roles", args->roles, "Role overrides: a JSON object or a file with one")->needs(bvh);
  build->add_option("--target", args->target,
                    "BVH file whose rig every clip is retargeted onto (default: the first file's)")->needs(bvh);
  synth->excludes(bvh);
  build->add_flag("--no-mirror", args->no_mirror, "Do not add mirrored copies of the clips");
  build->callback([args] { run_build(*args); });

  auto path = std::make_shared<std::string>();
  auto* info = db->add_subcommand("info", "Print a database file's figures");
  info->add_option("file", *path, "Database file")->required();
  info->callback([path] { run_info(*path); });
});

}  // namespace
