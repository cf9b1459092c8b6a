// `mmrl bench dist`: one data-parallel run per seed over the job's ranks (or one process), to the
// first iteration whose deterministic mean policy solves all fixed evaluation episodes (rank 0
// evaluates; evaluation time is kept apart). Prints training steps/s, time to 100%, what each rank
// handed to collectives and wrote to its sockets per update and per iteration, and the time the
// ranks spent in (or waiting at) collectives: the figures a scaling estimate needs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "native/cli/bench_app.h"
#include "native/cli/commands.h"
#include "native/cli/rank_job.h"
#include "native/cli/rank_runs.h"
#include "native/eval/evaluate.h"
#include "native/ppo/trainer.h"
#include "native/tasks/task_env.h"

namespace {

using namespace mmrl;

struct BenchDistArgs {
  int seeds = 3, eval_every = 1, threads = 1;
  int64_t steps = 0;
  std::string config, db, cache = "runs/.cache";
  std::vector<std::string> sets;
  cli::DistArgs dist;
};

// Bytes this process passed to write-type system calls so far (/proc/self/io wchar): around an
// iteration, where nothing else writes, that is its socket traffic (Gloo and the store).
double written_bytes() {
  std::ifstream in("/proc/self/io");
  std::string key;
  double v = 0;
  while (in >> key >> v)
    if (key == "wchar:") return v;
  return 0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// One seed's run: what rank 0 prints, and the per-rank traffic figures (summed over iterations).
struct SeedRun {
  int64_t hit_steps = -1;
  double hit_seconds = 0, seconds = 0, eval_seconds = 0, rollout = 0, update = 0;
  int64_t steps = 0;
  int iterations = 0, updates = 0;
  int64_t parameters = 0;  // trainable numbers: the gradient message's size
  double payload = 0, wchar = 0, calls = 0, comm_seconds = 0;  // this rank's
};

SeedRun run_seed(const ppo::PpoConfig& c, const Database& db, const SearchIndex& index, cli::RankJob& job,
                 int eval_every) {
  const auto& comm = job.comm();
  const int envs = comm ? ppo::rank_envs(c, job.world_size()) : c.num_envs;
  ppo::Trainer trainer(c, tasks::make_task_batch(c.env, db, index, envs), comm);
  trainer.synchronize();
  std::unique_ptr<tasks::BatchEnv> eval_env;
  if (job.rank() == 0) eval_env = tasks::make_task_batch(c.env, db, index, c.eval_episodes);
  const eval::Controller mean_policy = [&](tasks::BatchEnv&, const float* obs, int n, float* act) {
    trainer.act_mean(obs, n, act);
  };
  SeedRun run;
  run.parameters = static_cast<int64_t>(trainer.flat_parameters().size());
  while (!trainer.finished()) {
    const double p0 = comm ? comm->payload_bytes() : 0, w0 = written_bytes();
    const double k0 = comm ? comm->collective_calls() : 0, s0 = comm ? comm->collective_seconds() : 0;
    const ppo::IterationStats s = trainer.iterate();
    run.wchar += written_bytes() - w0;
    if (comm) {
      run.payload += comm->payload_bytes() - p0;
      run.calls += comm->collective_calls() - k0;
      run.comm_seconds += comm->collective_seconds() - s0;
    }
    run.iterations = s.iteration;
    run.steps = s.steps;
    run.seconds = s.wall_seconds;
    run.rollout += s.rollout_seconds;
    run.update += s.update_seconds;
    if (s.iteration % eval_every != 0 && !trainer.finished()) continue;
    float solved = 0;  // rank 0's verdict, for every rank
    if (job.rank() == 0) {
      const eval::EvalResult r = eval::evaluate(*eval_env, mean_policy, c.eval_seed, eval_env->step_seconds());
      run.eval_seconds += r.seconds;
      std::printf("  seed %llu  it %3d  %7lld steps  %6.2f s  train success %.2f  eval success %.2f\n",
                  static_cast<unsigned long long>(c.seed), s.iteration, static_cast<long long>(s.steps), s.wall_seconds,
                  s.success_ratio, r.success_ratio);
      std::fflush(stdout);
      solved = r.successes == r.episodes ? 1.0f : 0.0f;
    }
    if (comm) comm->all_reduce_sum(&solved, 1);
    if (solved > 0) {
      run.hit_steps = s.steps;
      run.hit_seconds = s.wall_seconds;
      break;
    }
  }
  return run;
}

void run_bench(const BenchDistArgs& a, cli::RankJob& job) {
  ppo::PpoConfig base;
  if (!a.config.empty()) base = ppo::load_config(a.config);
  if (a.steps > 0) base.total_steps = a.steps;
  base.threads = a.threads;
  for (const auto& s : a.sets) ppo::apply_override(base, s);
  ppo::validate(base);
  if (a.seeds <= 0 || a.eval_every <= 0) throw std::runtime_error("bench dist: --seeds and --eval-every must be > 0");
  const auto& comm = job.comm();
  const int W = job.world_size();
  ppo::rank_envs(base, W);  // refuses a split that does not divide

  const Database db = cli::rank_database(job, a.db, a.cache);
  const SearchIndex index(db);
  const bool lead = job.rank() == 0;
  if (lead)
    std::printf("config: %s, %d envs (%d ranks x %d) x %d steps, hidden %d, %d thread(s) a rank, eval %d episodes every %d it\n",
                base.env.c_str(), base.num_envs, W, base.num_envs / W, base.rollout_steps, base.hidden, base.threads,
                base.eval_episodes, a.eval_every);

  std::vector<double> hit_steps, hit_seconds, rates;
  SeedRun total;
  int unsolved = 0;
  for (int k = 0; k < a.seeds; ++k) {
    ppo::PpoConfig c = base;
    c.seed = base.seed + k;
    const SeedRun r = run_seed(c, db, index, job, a.eval_every);
    rates.push_back(r.steps / r.seconds);
    for (double SeedRun::*f : {&SeedRun::payload, &SeedRun::wchar, &SeedRun::calls, &SeedRun::comm_seconds,
                               &SeedRun::seconds, &SeedRun::rollout, &SeedRun::update})
      total.*f += r.*f;
    total.iterations += r.iterations;
    total.parameters = r.parameters;
    total.updates += r.iterations * c.update_epochs * c.num_minibatches;
    if (r.hit_steps >= 0) hit_steps.push_back(static_cast<double>(r.hit_steps)), hit_seconds.push_back(r.hit_seconds);
    else ++unsolved;
    if (lead) {
      if (r.hit_steps >= 0)
        std::printf("seed %llu: 100%% at %lld steps, %.2f s training, %.0f steps/s (eval %.2f s apart)\n",
                    static_cast<unsigned long long>(c.seed), static_cast<long long>(r.hit_steps), r.hit_seconds,
                    r.steps / r.seconds, r.eval_seconds);
      else
        std::printf("seed %llu: not solved within %lld steps (%.2f s training, %.0f steps/s)\n",
                    static_cast<unsigned long long>(c.seed), static_cast<long long>(r.steps), r.seconds, r.steps / r.seconds);
    }
  }
  // Every rank's traffic per iteration, gathered to rank 0.
  const double it = std::max(1, total.iterations);
  const double mine_fig[4] = {total.payload / it, total.wchar / it, total.calls / it, total.comm_seconds / it};
  std::vector<double> all(4 * static_cast<size_t>(W));
  if (comm) comm->all_gather(mine_fig, 4, all.data());
  else std::copy(mine_fig, mine_fig + 4, all.begin());
  if (!lead) return;
  std::printf("%d ranks x %d thread(s): median %.0f steps/s training; ", W, base.threads, median(rates));
  if (!hit_steps.empty())
    std::printf("median to 100%%: %.0f steps, %.2f s training (%d of %d seeds unsolved)\n", median(hit_steps),
                median(hit_seconds), unsolved, a.seeds);
  else
    std::printf("no seed reached 100%%\n");
  std::printf("per iteration (rank 0): %.3f s rollout, %.3f s update\n", total.rollout / it, total.update / it);
  if (!comm) return;
  const double updates_per_it = static_cast<double>(total.updates) / it;
  for (int r = 0; r < W; ++r) {
    const double* f = &all[4 * static_cast<size_t>(r)];
    std::printf("rank %d per iteration: %.0f collectives, %.1f kB handed to them, %.1f kB written to sockets, %.3f s in them"
                " (waits included)\n",
                r, f[2], f[0] / 1e3, f[1] / 1e3, f[3]);
  }
  std::printf("per optimizer update (%.0f an iteration): one all-reduce of %lld gradients + 5 statistics = %.1f kB a rank\n",
              updates_per_it, static_cast<long long>(total.parameters), 4.0 * (total.parameters + 5) / 1e3);
}

mmrl::cli::Registrar reg("bench_dist", [](CLI::App& app) {
  auto a = std::make_shared<BenchDistArgs>();
  CLI::App* bench = mmrl::cli::bench_app(app);
  CLI::App* cmd = bench->add_subcommand(
      "dist", "Data-parallel training over ranks: steps/s, time to 100% on the fixed episodes, traffic per update");
  cmd->add_option("--seeds", a->seeds, "seeds (config seed, +1, ...), one run each")->capture_default_str();
  cmd->add_option("--steps", a->steps, "step budget per seed (default: the config's)");
  cmd->add_option("--threads", a->threads, "torch threads a rank")->capture_default_str();
  cmd->add_option("--eval-every", a->eval_every, "iterations between evaluations")->capture_default_str();
  cmd->add_option("--config", a->config, "JSON config")->check(CLI::ExistingFile);
  cmd->add_option("--set", a->sets, "override a config key: --set key=value");
  cmd->add_option("--db", a->db, "database file (default: synthesized seed 1, 4 min, mirrored; cached)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cli::add_dist_options(cmd, a->dist);
  cmd->callback([a] {
    cli::run_job(a->dist, "bench-dist", [&](cli::RankJob& job) {
      run_bench(*a, job);
      job.finish();
    });
  });
});

}  // namespace
