// `mmrl bench train`: per seed, env steps and training seconds until the deterministic mean
// policy first solves all fixed evaluation episodes; evaluation time is reported apart.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "shared/anim/rng.h"
#include "native/cli/bench_app.h"
#include "native/cli/commands.h"
#include "native/eval/evaluate.h"
#include "native/tasks/run_database.h"
#include "native/tasks/task_env.h"
#include "native/ppo/trainer.h"

namespace {

using namespace mmrl;

struct BenchArgs {
  int seeds = 3, eval_every = 1, threads = 2;
  int64_t steps = 0;
  bool full = false;
  std::string config, db, cache = "runs/.cache";
  std::vector<std::string> sets;
  CLI::Option* threads_opt = nullptr;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// Env steps per second with random actions: what training could reach if PPO cost nothing.
double env_only_steps_per_second(tasks::BatchEnv& batch, int steps) {
  const int n = batch.size();
  std::vector<float> obs(static_cast<size_t>(n) * batch.observation_size()), actions(static_cast<size_t>(n) * 12);
  std::vector<StepInfo> infos(n);
  std::mt19937_64 rng(1);
  mmrl::rng::Normal nd;
  batch.reset(1, obs.data());
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    for (float& a : actions) a = nd(rng);
    batch.step(actions.data(), obs.data(), infos.data());
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(steps) * n / sec;
}

void run_bench(const BenchArgs& a) {
  ppo::PpoConfig base;
  if (!a.config.empty()) base = ppo::load_config(a.config);
  if (a.steps > 0) base.total_steps = a.steps;
  if (a.threads_opt->count()) base.threads = a.threads;
  for (const auto& s : a.sets) ppo::apply_override(base, s);
  if (a.seeds <= 0 || a.eval_every <= 0) throw std::runtime_error("bench train: --seeds and --eval-every must be > 0");

  const auto t_db = std::chrono::steady_clock::now();
  const Database db = tasks::run_database(a.db, a.cache);
  const SearchIndex index(db);
  std::printf("database %016llx: %d frames (ready in %.1f s)\n", static_cast<unsigned long long>(db.id), db.frames,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t_db).count());
  std::printf("config: %s, %d envs x %d steps, hidden %d %s, %d threads, budget %lld steps, eval %d episodes every %d it\n",
              base.env.c_str(), base.num_envs, base.rollout_steps, base.hidden, base.activation.c_str(), base.threads,
              static_cast<long long>(base.total_steps), base.eval_episodes, a.eval_every);

  std::vector<double> solved_steps, solved_seconds;
  int unsolved = 0;
  for (int k = 0; k < a.seeds; ++k) {
    ppo::PpoConfig c = base;
    c.seed = base.seed + k;
    ppo::Trainer trainer(c, tasks::make_task_batch(c.env, db, index, c.num_envs));
    auto eval_env = tasks::make_task_batch(c.env, db, index, c.eval_episodes);
    const eval::Controller mean_policy = [&](tasks::BatchEnv&, const float* obs, int n, float* act) {
      trainer.act_mean(obs, n, act);
    };
    double eval_seconds = 0, best = 0;
    int64_t hit_steps = -1;
    double hit_seconds = 0;
    ppo::IterationStats s;
    while (!trainer.finished()) {
      s = trainer.iterate();
      if (s.iteration % a.eval_every != 0 && !trainer.finished()) continue;
      const eval::EvalResult r = eval::evaluate(*eval_env, mean_policy, c.eval_seed, eval_env->step_seconds());
      eval_seconds += r.seconds;
      best = std::max(best, r.success_ratio);
      std::printf("  seed %llu  it %3d  %7lld steps  %6.2f s  train success %.2f  eval success %.2f  return %.2f\n",
                  static_cast<unsigned long long>(c.seed), s.iteration, static_cast<long long>(s.steps), s.wall_seconds,
                  s.success_ratio, r.success_ratio, r.mean_return);
      if (r.successes == r.episodes && hit_steps < 0) {
        hit_steps = s.steps;
        hit_seconds = s.wall_seconds;
        if (!a.full) break;
      }
    }
    if (hit_steps >= 0) {
      solved_steps.push_back(static_cast<double>(hit_steps));
      solved_seconds.push_back(hit_seconds);
      std::printf("seed %llu: 100%% at %lld steps, %.2f s training (eval %.2f s apart)\n",
                  static_cast<unsigned long long>(c.seed), static_cast<long long>(hit_steps), hit_seconds, eval_seconds);
    } else {
      ++unsolved;
      std::printf("seed %llu: not solved within %lld steps (best eval success %.2f, %.2f s training)\n",
                  static_cast<unsigned long long>(c.seed), static_cast<long long>(s.steps), best, s.wall_seconds);
    }
  }
  if (!solved_steps.empty())
    std::printf("median over %zu solved seeds: %.0f steps, %.2f s training to 100%%  (%d of %d seeds unsolved)\n",
                solved_steps.size(), median(solved_steps), median(solved_seconds), unsolved, a.seeds);
  else
    std::printf("no seed reached 100%%\n");

  auto batch = tasks::make_task_batch(base.env, db, index, base.num_envs);
  std::printf("env-only throughput: %.0f steps/s (%d envs, random actions)\n",
              env_only_steps_per_second(*batch, 300), base.num_envs);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak memory (ru_maxrss): %.1f MB\n", ru.ru_maxrss / 1024.0);
}

mmrl::cli::Registrar reg("bench_train", [](CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* bench = mmrl::cli::bench_app(app);
  CLI::App* cmd = bench->add_subcommand("train", "Steps and seconds until PPO solves all fixed plane episodes");
  cmd->add_option("--seeds", a->seeds, "seeds (config seed, +1, ...)")->capture_default_str();
  cmd->add_option("--steps", a->steps, "step budget per seed (default: the config's)");
  a->threads_opt = cmd->add_option("--threads", a->threads, "torch threads (default: the config's)");
  cmd->add_option("--eval-every", a->eval_every, "iterations between evaluations")->capture_default_str();
  cmd->add_flag("--full", a->full, "keep training after 100% (default: stop at the first)");
  cmd->add_option("--config", a->config, "JSON config")->check(CLI::ExistingFile);
  cmd->add_option("--set", a->sets, "override a config key: --set key=value");
  cmd->add_option("--db", a->db, "database file (default: synthesized seed 1, 4 min, mirrored; cached)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cmd->callback([a] { run_bench(*a); });
});

}  // namespace
