// mmrl synth: writes the procedural locomotion data set as BVH files (plus a labels.json of segments).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/io/atomic_file.h"
#include "shared/synth/synthesizer.h"

namespace {

struct SynthArgs {
  std::string out;
  uint64_t seed = 1;
  double minutes = 10.0;
  double clip_seconds = 40.0;
};

void run_synth(const SynthArgs& a) {
  mmrl::SynthOptions o;
  o.seed = a.seed;
  o.minutes = a.minutes;
  o.clip_seconds = a.clip_seconds;
  const auto start = std::chrono::steady_clock::now();
  const auto clips = mmrl::synthesize_locomotion(o);
  const double synth_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) throw std::runtime_error("cannot create output folder '" + a.out + "'");

  nlohmann::json labels = nlohmann::json::object();
  double total = 0.0;
  for (const auto& c : clips) {
    const fs::path path = fs::path(a.out) / (c.name + ".bvh");
    mmrl::save_bvh_file(path.string(), c.bvh);
    const double seconds = c.bvh.frames * c.bvh.frame_time;
    total += seconds;
    std::printf("%-20s %6d frames %7.1f s  %s\n", c.name.c_str(), c.bvh.frames, seconds, path.string().c_str());
    nlohmann::json segs = nlohmann::json::array();
    for (const auto& s : c.segments)
      segs.push_back({{"kind", s.kind}, {"first", s.first}, {"last", s.last}, {"speed", s.speed}, {"turn_deg", s.turn_deg}});
    labels[c.name] = segs;
  }
  const fs::path label_path = fs::path(a.out) / "labels.json";
  mmrl::io::write_file_atomic(label_path.string(), labels.dump(1) + "\n");
  std::printf("total: %zu clips, %.1f s (%.2f min), seed %llu, centimetres, Y up, 60 fps; synthesized in %.3f s\n",
              clips.size(), total, total / 60.0, static_cast<unsigned long long>(a.seed), synth_seconds);
}

mmrl::cli::Registrar reg("synth", [](CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* sub = app.add_subcommand("synth", "Write the procedural locomotion data set as BVH files");
  sub->add_option("--out", args->out, "Output folder (created if missing)")->required();
  sub->add_option("--seed", args->seed, "Random seed (same seed, same files)")->check(mmrl::cli::any_seed());
  sub->add_option("--minutes", args->minutes, "Total length in minutes")->check(mmrl::cli::in_range<double>(0.01, 600.0));
  sub->add_option("--clip-seconds", args->clip_seconds, "Length of each clip in seconds")->check(mmrl::cli::in_range<double>(10.0, 3600.0));
  sub->callback([args] { run_synth(*args); });
});

}  // namespace
