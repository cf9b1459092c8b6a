// `mmrl bench search`: brute force vs the exact index on realistic RL queries
// (c of one frame + t of another + noise), single thread, plus index build time and size.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "native/cli/bench_app.h"
#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "shared/db/database_sources.h"
#include "shared/search/search_benchmark.h"

namespace {

struct Options {
  int frames = 60000;
  int queries = 2000;
  std::string db_path;
  uint64_t seed = 1;
  bool no_mirror = false;
};

void run(const Options& o) {
  if (o.frames <= 0) throw std::invalid_argument("bench search: --frames must be positive");
  if (o.queries <= 0) throw std::invalid_argument("bench search: --queries must be positive");
  const auto t0 = std::chrono::steady_clock::now();
  mmrl::Database base;
  if (!o.db_path.empty()) {
    base = mmrl::load_database(o.db_path);
  } else {
    // Synthesize about the requested size (mirroring doubles it).
    const double minutes = o.frames / 60.0 / 60.0 / (o.no_mirror ? 1.0 : 2.0) * 1.02;
    base = mmrl::build_default_database(o.seed, minutes, !o.no_mirror);
  }
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("database     %d frames (%s, %.1f s)\n", base.frames, o.db_path.empty() ? "synthesized" : o.db_path.c_str(),
              load_s);
  // Too small: repeat it with small per-copy offsets (similar takes, not duplicates).
  const mmrl::Database* db = &base;
  mmrl::Database grown;
  if (base.frames < o.frames) {
    grown = mmrl::replicate_features(base, o.frames, 0.05f, o.seed);
    db = &grown;
    std::printf("replicated   to %d frames (features + noise 0.05)\n", grown.frames);
  }
  const mmrl::SearchBenchmark b = mmrl::run_search_benchmark(*db, o.queries, o.seed + 1);
  const mmrl::SearchTiming& t = b.timing;
  std::printf("frames       %d, searchable %d, queries %d (c of a random frame, t of another + noise 0.05)\n", b.frames,
              b.searchable, t.queries);
  std::printf("brute force  %9.2f us/query\n", t.brute_us);
  std::printf("index        %9.2f us/query   (%.1fx faster)\n", t.index_us, t.brute_us / t.index_us);
  std::printf("index batch  %9.2f us/query\n", t.batch_us);
  std::printf("index build  %9.1f ms, %zu bytes (%.2f MB, %.0f bytes/frame)\n", b.build_ms, b.index_bytes,
              b.index_bytes / 1048576.0, static_cast<double>(b.index_bytes) / std::max(1, b.searchable));
  std::printf("exactness    %d of %d searches differ from brute force in cost (> 1e-5)\n", t.mismatches, 2 * t.queries);
  if (t.mismatches) throw std::runtime_error("bench search: index is not exact on this data");
}

mmrl::cli::Registrar reg("bench", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* bench = mmrl::cli::bench_app(app);
  CLI::App* cmd = bench->add_subcommand("search", "Nearest-frame search speed: brute force vs the exact index");
  cmd->add_option("--frames", o->frames, "database size to benchmark (synthesized, replicated if needed)")
      ->capture_default_str()->check(mmrl::cli::in_range<int>(1, 10000000));
  cmd->add_option("--queries", o->queries, "realistic queries timed")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 1000000));
  cmd->add_option("--db", o->db_path, "database file to start from instead of synthesizing")->check(CLI::ExistingFile);
  cmd->add_option("--seed", o->seed, "synthesizer and query seed")->capture_default_str()->check(mmrl::cli::any_seed());
  cmd->add_flag("--no-mirror", o->no_mirror, "synthesize without mirrored copies");
  cmd->callback([o] { run(*o); });
});

}  // namespace
