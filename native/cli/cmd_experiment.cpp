// `mmrl experiment ablation`: the paper's ablation on the obstacle task. Three configurations
// (ours, no hit reward, no curriculum) trained on the same seeds and step budget, each policy
// and the obstacle-blind baseline evaluated on the same fixed episodes at level 10; then one
// gnuplot picture (return and success per iteration, min/max band over seeds, level) and a
// markdown table.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/cli/rank_runs.h"
#include "native/onnx/onnx_export.h"
#include "native/eval/baseline_controller.h"
#include "native/eval/evaluate.h"
#include "native/tasks/run_database.h"
#include "native/ppo/run_log.h"
#include "native/tasks/task_env.h"
#include "native/ppo/trainer.h"
#include "shared/io/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using namespace mmrl;
using Clock = std::chrono::steady_clock;

struct Options {
  int64_t steps = 1000000;
  int seeds = 1, eval_episodes = 200, threads = 2;
  bool is_short = false, with_teacher = false;
  std::string out = "runs/ablation", config, db, cache = "runs/.cache";
  std::vector<std::string> sets;  // config overrides (key=value), e.g. another obstacle scene
  cli::DistArgs dist;  // the 3 x seeds runs spread over the job's ranks
};

struct Variant { const char* name; const char* title; bool hit_reward, curriculum; };
const Variant kVariants[] = {{"ours", "ours", true, true},
                             {"no_hit_reward", "w/o hit reward", false, true},
                             {"no_curriculum", "w/o curriculum", true, false}};

struct SeedRun {
  std::vector<ppo::IterationStats> curve;
  eval::EvalResult eval;
  int level = 0;
  double wall = 0;
};

// In the scene of `c` (its obstacle keys), with c's hit reward, at level 10.
eval::EvalResult evaluate_at_level10(const Database& db, const SearchIndex& index, const Options& o,
                                    const ppo::PpoConfig& c, const eval::Controller& controller) {
  auto batch = tasks::make_eval_batch("obstacles", db, index, o.eval_episodes, ppo::task_options(c));
  return eval::evaluate(*batch, controller, c.eval_seed, batch->step_seconds());
}

SeedRun train_one(const Database& db, const SearchIndex& index, const Options& o, const ppo::PpoConfig& base,
                  const Variant& v, uint64_t seed, const std::string& dir) {
  ppo::PpoConfig c = base;
  c.env = "obstacles";
  c.seed = seed;
  c.total_steps = o.steps;
  c.threads = o.threads;
  c.hit_reward = v.hit_reward;
  c.curriculum = v.curriculum;
  ppo::validate(c);
  fs::create_directories(dir);
  io::write_file_atomic(dir + "/config.json", ppo::to_json(c) + "\n");
  ppo::Trainer trainer(c, tasks::make_task_batch("obstacles", db, index, c.num_envs, ppo::task_options(c)));
  ppo::RunLog log(dir, -1);
  SeedRun r;
  while (!trainer.finished()) {
    r.curve.push_back(trainer.iterate());
    log.append(r.curve.back());
    const auto& s = r.curve.back();
    if (s.iteration % 10 == 0)
      std::fprintf(stderr, "  %s seed %llu: iter %d, %lld steps, %.0f s, return %.2f, success %.2f, level %d\n",
                   v.name, static_cast<unsigned long long>(seed), s.iteration, static_cast<long long>(s.steps),
                   s.wall_seconds, s.mean_return, s.success_ratio, s.level);
  }
  r.level = trainer.env().level();
  r.wall = trainer.wall_seconds();
  onnx_policy::PolicyWeights w = trainer.policy_weights();
  w.meta.database_id = db.id;
  w.meta.command_line = "mmrl experiment ablation (" + std::string(v.name) + ")";
  onnx_policy::export_onnx(w, dir + "/policy.onnx");
  r.eval = evaluate_at_level10(
      db, index, o, c,
      [&trainer](tasks::BatchEnv&, const float* obs, int n, float* actions) { trainer.act_mean(obs, n, actions); });
  {
    std::ostringstream e;
    e << "{\"success_ratio\":" << r.eval.success_ratio << ",\"collisions\":" << r.eval.collisions
      << ",\"episodes\":" << r.eval.episodes << ",\"time_mean\":" << r.eval.time_mean << "}\n";
    io::write_file_atomic(dir + "/eval.json", e.str());
  }
  return r;
}

// What rank 0 needs of a run another rank trained (its directory stays where it was trained).
std::string run_to_json(const SeedRun& r) {
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& s : r.curve) curve.push_back({s.steps, s.mean_return, s.success_ratio, s.level});
  return nlohmann::json{{"curve", curve}, {"level", r.level}, {"wall", r.wall},
                        {"eval", {r.eval.success_ratio, r.eval.collisions, r.eval.episodes, r.eval.time_mean}}}
      .dump();
}

SeedRun run_from_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  SeedRun r;
  int it = 0;
  for (const auto& c : j.at("curve")) {
    ppo::IterationStats s;
    s.iteration = ++it;
    s.steps = c.at(0).get<int64_t>();
    s.mean_return = c.at(1).get<double>();
    s.success_ratio = c.at(2).get<double>();
    s.level = c.at(3).get<int>();
    r.curve.push_back(s);
  }
  r.level = j.at("level").get<int>();
  r.wall = j.at("wall").get<double>();
  const auto& e = j.at("eval");
  r.eval.success_ratio = e.at(0).get<double>();
  r.eval.collisions = e.at(1).get<int>();
  r.eval.episodes = e.at(2).get<int>();
  r.eval.time_mean = e.at(3).get<double>();
  return r;
}

// Per iteration over seeds: steps, return mean/min/max, success mean/min/max, level mean.
void write_band_csv(const std::string& path, const std::vector<SeedRun>& runs) {
  std::ostringstream f;
  f << "iteration,steps,return_mean,return_min,return_max,success_mean,success_min,success_max,level_mean\n";
  size_t iters = runs[0].curve.size();
  for (const SeedRun& r : runs) iters = std::min(iters, r.curve.size());
  for (size_t i = 0; i < iters; ++i) {
    double rm = 0, rlo = 1e30, rhi = -1e30, sm = 0, slo = 1e30, shi = -1e30, lv = 0;
    for (const SeedRun& r : runs) {
      const auto& s = r.curve[i];
      rm += s.mean_return / runs.size(), sm += s.success_ratio / runs.size(), lv += double(s.level) / runs.size();
      rlo = std::min(rlo, s.mean_return), rhi = std::max(rhi, s.mean_return);
      slo = std::min(slo, s.success_ratio), shi = std::max(shi, s.success_ratio);
    }
    f << i + 1 << "," << runs[0].curve[i].steps << "," << rm << "," << rlo << "," << rhi << "," << sm << "," << slo
      << "," << shi << "," << lv << "\n";
  }
  io::write_file_atomic(path, f.str());
}

std::string plot_script(const std::string& out, bool band) {
  std::ostringstream s;
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c"};
  auto panel = [&](const char* title, const char* ylabel, int mean, int lo, int hi, bool unit) {
    s << "set title '" << title << "'\nset xlabel 'iteration'\nset ylabel '" << ylabel << "'\n"
      << (unit ? "set yrange [0:1.05]\n" : "set autoscale y\n") << "plot ";
    for (int k = 0; k < 3; ++k) {
      const std::string csv = "'" + out + "/" + kVariants[k].name + "/curve.csv'";
      if (k) s << ", \\\n     ";
      if (band && lo > 0)
        s << csv << " skip 1 using 1:" << lo << ":" << hi << " with filledcurves fs transparent solid 0.2 noborder lc rgb '"
          << colors[k] << "' notitle, \\\n     ";
      s << csv << " skip 1 using 1:" << mean << " with lines lw 2 lc rgb '" << colors[k] << "' title '"
        << kVariants[k].title << "'";
    }
    s << "\n";
  };
  s << "# written by `mmrl experiment ablation`; run with: gnuplot " << out << "/ablation.gp\n"
    << "set datafile separator ','\nset grid\nset key bottom right\n"
    << "set terminal pngcairo size 1500,500 font 'Sans,11'\nset output '" << out << "/ablation.png'\n"
    << "set multiplot layout 1,3 title 'Obstacle task ablation" << (band ? " (mean, min/max over seeds)" : "") << "'\n";
  panel("episode return", "mean episode return", 3, 4, 5, false);
  panel("success ratio", "success ratio", 6, 7, 8, true);
  s << "set yrange [0:10.5]\n";
  panel("curriculum level", "level", 9, 0, 0, false);
  s << "unset multiplot\nset output\n";
  return s.str();
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "mean" or "mean [min..max]" over seeds.
template <class Get>
std::string over_seeds(const std::vector<SeedRun>& runs, const char* f, Get get) {
  double m = 0, lo = 1e30, hi = -1e30;
  for (const SeedRun& r : runs) m += get(r) / runs.size(), lo = std::min(lo, get(r)), hi = std::max(hi, get(r));
  if (runs.size() == 1) return fmt(f, m);
  return fmt(f, m) + " [" + fmt(f, lo) + ".." + fmt(f, hi) + "]";
}

void run_ablation(Options o, cli::RankJob& job) {
  if (o.is_short) o.steps = std::min<int64_t>(o.steps, 98304);  // 24 iterations of 4096 steps
  if (o.steps <= 0 || o.seeds <= 0 || o.eval_episodes <= 0)
    throw std::invalid_argument("experiment: --steps, --seeds and --eval-episodes must be positive");
  ppo::PpoConfig base;
  std::string config = o.config;
  if (config.empty() && fs::exists("configs/obstacles.json")) config = "configs/obstacles.json";
  if (!config.empty()) base = ppo::load_config(config);
  else base.rollout_steps = 64;  // longer than the plane default: episodes at level 10 take ~30 steps
  for (const std::string& s : o.sets) ppo::apply_override(base, s);
  // The paper's ablation is about PPO's hit reward and curriculum: the teacher is off unless asked for.
  if (!o.with_teacher) base.teacher.clear();
  const auto t0 = Clock::now();
  const Database db = cli::rank_database(job, o.db, o.cache);
  const SearchIndex index(db);
  fs::create_directories(o.out);
  const bool lead = job.rank() == 0;
  if (lead)
    std::printf("ablation: 3 configurations x %d seed(s) x %lld steps (%d envs x %d steps per iteration), config %s, "
                "db %d frames, teacher %s; evaluation: %d fixed episodes at level 10 (seed %llu)\n",
                o.seeds, static_cast<long long>(o.steps), base.num_envs, base.rollout_steps,
                config.empty() ? "built-in" : config.c_str(), db.frames,
                base.teacher.empty() ? "off" : base.teacher.c_str(), o.eval_episodes,
                static_cast<unsigned long long>(base.eval_seed));
  std::fflush(stdout);

  // Run j: configuration j / seeds, seed j % seeds + 1; each rank trains its share (rank j % ranks).
  const std::vector<std::string> done = cli::spread_runs(job, "ablation/run", 3 * o.seeds, [&](int j) {
    const Variant& v = kVariants[j / o.seeds];
    const int seed = j % o.seeds + 1;
    return run_to_json(train_one(db, index, o, base, v, static_cast<uint64_t>(seed),
                                 o.out + "/" + v.name + "/seed" + std::to_string(seed)));
  });
  if (!lead) return;
  std::vector<std::vector<SeedRun>> results;
  for (int k = 0; k < 3; ++k) {
    std::vector<SeedRun> runs;
    for (int s = 0; s < o.seeds; ++s) runs.push_back(run_from_json(done[static_cast<size_t>(k * o.seeds + s)]));
    write_band_csv(o.out + "/" + kVariants[k].name + "/curve.csv", runs);
    results.push_back(std::move(runs));
  }
  const eval::EvalResult baseline = evaluate_at_level10(db, index, o, base, eval::baseline_controller());

  std::ostringstream t;
  t << "| configuration | success ratio | collision rate | time to target (s) | level reached | training wall (s) |\n"
    << "|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < results.size(); ++k) {
    const auto& runs = results[k];
    t << "| " << kVariants[k].title << " | " << over_seeds(runs, "%.3f", [](const SeedRun& r) { return r.eval.success_ratio; })
      << " | " << over_seeds(runs, "%.3f", [](const SeedRun& r) { return double(r.eval.collisions) / r.eval.episodes; })
      << " | " << over_seeds(runs, "%.2f", [](const SeedRun& r) { return r.eval.time_mean; }) << " | "
      << over_seeds(runs, "%.0f", [](const SeedRun& r) { return double(r.level); }) << " | "
      << over_seeds(runs, "%.0f", [](const SeedRun& r) { return r.wall; }) << " |\n";
  }
  t << "| baseline (ignores obstacles) | " << fmt("%.3f", baseline.success_ratio) << " | "
    << fmt("%.3f", double(baseline.collisions) / baseline.episodes) << " | " << fmt("%.2f", baseline.time_mean)
    << " | - | - |\n";
  const double total = std::chrono::duration<double>(Clock::now() - t0).count();
  std::ostringstream md;
  md << "# Obstacle task ablation\n\n" << o.seeds << " seed(s) x " << o.steps << " env steps per configuration; "
     << "teacher " << (base.teacher.empty() ? "off" : base.teacher) << "; scene " << base.obstacle_count
     << " discs in a " << fmt("%.1f", base.obstacle_arena) << " m arena at up to " << fmt("%.2f", base.obstacle_max_speed)
     << " m/s; sensor planes: now";
  for (float t : base.sensor_lookahead) md << ", +" << fmt("%.2g", t) << " s";
  md << "; ";
  for (const std::string& s : o.sets) md << "`--set " << s << "`; ";
  md
     << o.eval_episodes << " fixed evaluation episodes at level 10 (eval seed " << base.eval_seed
     << "), deterministic policy (action mean). Wall time of the whole experiment: " << fmt("%.0f", total)
     << " s.\n\n" << t.str() << "\n![ablation](ablation.png)\n";
  io::write_file_atomic(o.out + "/results.md", md.str());
  std::printf("\n%s\n", t.str().c_str());

  const bool band = o.seeds > 1;
  io::write_file_atomic(o.out + "/ablation.gp", plot_script(o.out, band));
  const std::string cmd = "gnuplot '" + o.out + "/ablation.gp' 2>&1";
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0 && std::system(cmd.c_str()) == 0)
    std::printf("wrote %s/ablation.png, %s/results.md (%.0f s in all)\n", o.out.c_str(), o.out.c_str(), total);
  else
    std::printf("wrote %s/ablation.gp (gnuplot not available or failed: no picture), %s/results.md (%.0f s)\n",
                o.out.c_str(), o.out.c_str(), total);
}

mmrl::cli::Registrar reg("experiment", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* exp = app.add_subcommand("experiment", "Experiments of the paper");
  exp->require_subcommand(1);
  CLI::App* cmd = exp->add_subcommand("ablation", "Obstacle task: ours vs no hit reward vs no curriculum");
  cmd->add_option("--steps", o->steps, "env steps per configuration and seed")->capture_default_str()->check(mmrl::cli::in_range<int64_t>(1, ppo::kMaxTotalSteps));
  cmd->add_option("--seeds", o->seeds, "seeds per configuration (1..K)")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100));
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_flag("--short", o->is_short, "at most 98304 steps per configuration (about 10 minutes in all)");
  cmd->add_flag("--with-teacher", o->with_teacher, "keep the config's teacher (default: off, the paper's PPO)");
  cmd->add_option("--eval-episodes", o->eval_episodes, "fixed evaluation episodes at level 10")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000));
  cmd->add_option("--threads", o->threads, "teacher worker threads")->capture_default_str()->check(mmrl::cli::in_range<int>(1, ppo::kMaxThreads));
  cmd->add_option("--config", o->config, "PPO config (default configs/obstacles.json when present)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o->sets,
                  "override a config key for every run: --set key=value (repeatable; e.g. obstacle_max_speed=1.6)");
  cmd->add_option("--db", o->db, "database file (default: the training default, cached)")->check(CLI::ExistingFile);
  cmd->add_option("--cache", o->cache, "cache of the default database")->capture_default_str();
  cli::add_dist_options(cmd, o->dist);
  cmd->callback([o] {
    cli::run_job(o->dist, "experiment-ablation", [&](cli::RankJob& job) {
      run_ablation(*o, job);
      job.finish();
    });
  });
});

}  // namespace
