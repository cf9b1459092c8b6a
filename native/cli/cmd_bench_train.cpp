// `mmrl bench train`: per seed, env steps and training seconds until the deterministic mean
// policy first solves all fixed evaluation episodes; evaluation time is reported apart. Over the
// ranks of a job (--nproc / --rank ...) the seeds' runs are spread over the ranks, or with
// --data-parallel each seed's run is one data-parallel run over all of them (rank 0 evaluates),
// and the traffic per iteration and per update is printed too: the figures a scaling estimate needs.
// Run idle and with the other cores busy (--load), since a shared machine is the usual case.
#include <signal.h>
#include <sys/wait.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "shared/anim/rng.h"
#include "native/cli/bench_app.h"
#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/cli/rank_runs.h"
#include "native/eval/evaluate.h"
#include "native/tasks/task_env.h"
#include "native/ppo/trainer.h"

namespace {

using namespace mmrl;

struct BenchArgs {
  int seeds = 3, eval_every = 1, threads = 2, torch_threads = 1;
  std::string load = "both";
  int64_t steps = 0;
  bool full = false, data_parallel = false;
  std::string config, db, cache = "runs/.cache";
  std::vector<std::string> sets;
  CLI::Option *threads_opt = nullptr, *torch_threads_opt = nullptr;
  cli::DistArgs dist;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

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

// The other cores made busy, as a build beside the training does: one spinning child process per core
// but one. Killed when the scope ends.
class BusyCores {
 public:
  explicit BusyCores(int n) {
    for (int i = 0; i < n; ++i) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        for (volatile unsigned long k = 0;; k = k + 1) {
        }
      }
      if (pid > 0) pids_.push_back(pid);
    }
  }
  ~BusyCores() {
    for (pid_t pid : pids_) ::kill(pid, SIGKILL);
    for (pid_t pid : pids_) ::waitpid(pid, nullptr, 0);
  }
  BusyCores(const BusyCores&) = delete;
  BusyCores& operator=(const BusyCores&) = delete;

 private:
  std::vector<pid_t> pids_;
};

// One seed's run to the first iteration that solves all fixed episodes (or the budget), and what
// this rank's collectives cost on the way (data-parallel: comm set; rank 0 evaluates, all stop).
struct SeedRun {
  int64_t hit_steps = -1, steps = 0, parameters = 0;
  double hit_seconds = 0, seconds = 0, eval_seconds = 0, best = 0, rollout = 0, update = 0;
  int iterations = 0, updates = 0;
  double payload = 0, wchar = 0, calls = 0, comm_seconds = 0;  // summed over iterations
};

SeedRun run_seed(const ppo::PpoConfig& c, const Database& db, const SearchIndex& index, const BenchArgs& a,
                 const std::shared_ptr<ppo::Communicator>& comm) {
  const bool evaluates = !comm || comm->rank() == 0;
  const int envs = comm ? ppo::rank_envs(c, comm->world_size()) : c.num_envs;
  ppo::Trainer trainer(c, tasks::make_task_batch(c.env, db, index, envs, ppo::task_options(c)), comm);
  trainer.synchronize();
  std::unique_ptr<tasks::BatchEnv> eval_env;
  if (evaluates) eval_env = tasks::make_task_batch(c.env, db, index, c.eval_episodes, ppo::task_options(c));
  const eval::Controller mean_policy = [&](tasks::BatchEnv&, const float* obs, int n, float* act) {
    trainer.act_mean(obs, n, act);
  };
  SeedRun run;
  run.parameters = static_cast<int64_t>(trainer.flat_parameters().size());
  while (!trainer.finished()) {
    const double p0 = comm ? comm->payload_bytes() : 0, k0 = comm ? comm->collective_calls() : 0;
    const double s0 = comm ? comm->collective_seconds() : 0, w0 = written_bytes();
    const ppo::IterationStats s = trainer.iterate();
    if (comm) {
      run.wchar += written_bytes() - w0;
      run.payload += comm->payload_bytes() - p0;
      run.calls += comm->collective_calls() - k0;
      run.comm_seconds += comm->collective_seconds() - s0;
    }
    run.iterations = s.iteration;
    run.updates += c.update_epochs * c.num_minibatches;
    run.steps = s.steps;
    run.seconds = s.wall_seconds;
    run.rollout += s.rollout_seconds;
    run.update += s.update_seconds;
    if (s.iteration % a.eval_every != 0 && !trainer.finished()) continue;
    float solved = 0;  // the evaluating rank's verdict, for every rank
    if (evaluates) {
      const eval::EvalResult r = eval::evaluate(*eval_env, mean_policy, c.eval_seed, eval_env->step_seconds());
      run.eval_seconds += r.seconds;
      run.best = std::max(run.best, r.success_ratio);
      std::printf("  seed %llu  it %3d  %7lld steps  %6.2f s  train success %.2f  eval success %.2f  return %.2f\n",
                  static_cast<unsigned long long>(c.seed), s.iteration, static_cast<long long>(s.steps),
                  s.wall_seconds, s.success_ratio, r.success_ratio, r.mean_return);
      std::fflush(stdout);
      solved = r.successes == r.episodes ? 1.0f : 0.0f;
    }
    if (comm) comm->all_reduce_sum(&solved, 1);
    if (solved > 0 && run.hit_steps < 0) {
      run.hit_steps = s.steps;
      run.hit_seconds = s.wall_seconds;
      if (!a.full) break;
    }
  }
  if (evaluates) {
    if (run.hit_steps >= 0)
      std::printf("seed %llu: 100%% at %lld steps, %.2f s training, %.0f steps/s (eval %.2f s apart)\n",
                  static_cast<unsigned long long>(c.seed), static_cast<long long>(run.hit_steps), run.hit_seconds,
                  run.steps / run.seconds, run.eval_seconds);
    else
      std::printf("seed %llu: not solved within %lld steps (best eval success %.2f, %.2f s training, %.0f steps/s)\n",
                  static_cast<unsigned long long>(c.seed), static_cast<long long>(run.steps), run.best, run.seconds,
                  run.steps / run.seconds);
    std::fflush(stdout);
  }
  return run;
}

// Data-parallel (collective): rank 0 prints every rank's traffic per iteration, the gradient
// message, and what the collectives cost alone.
void print_traffic(const std::vector<SeedRun>& runs, ppo::Communicator& comm) {
  SeedRun t;
  for (const SeedRun& r : runs) {
    for (double SeedRun::*f : {&SeedRun::payload, &SeedRun::wchar, &SeedRun::calls, &SeedRun::comm_seconds}) t.*f += r.*f;
    t.iterations += r.iterations, t.updates += r.updates, t.parameters = r.parameters;
  }
  const double it = std::max(1, t.iterations);
  const double mine[4] = {t.payload / it, t.wchar / it, t.calls / it, t.comm_seconds / it};
  const int W = comm.world_size();
  std::vector<double> all(4 * static_cast<size_t>(W));
  comm.all_gather(mine, 4, all.data());
  // The collectives alone, the ranks idle otherwise: what the network (here loopback) costs without
  // the waits for a slower rank that the training figures include.
  auto timed = [&](int reps, int64_t n, bool gather) {
    std::vector<float> x(static_cast<size_t>(n), 1.0f), out(x.size() * W);
    comm.all_reduce_sum(x.data(), n);  // warm-up
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < reps; ++k) gather ? comm.all_gather(x.data(), n, out.data()) : comm.all_reduce_sum(x.data(), n);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
  };
  const double grad_s = timed(50, t.parameters + 5, false), small_s = timed(200, 68, true);
  if (comm.rank() != 0) return;
  std::printf("collectives alone: all-reduce of the gradients %.3f ms, all-gather of 272 B (the plane task's normalizer message) %.3f ms\n",
              grad_s * 1e3, small_s * 1e3);
  for (int r = 0; r < W; ++r) {
    const double* f = &all[4 * static_cast<size_t>(r)];
    std::printf("rank %d per iteration: %.0f collectives, %.1f kB handed to them, %.1f kB written to sockets, "
                "%.3f s in them (waits included)\n",
                r, f[2], f[0] / 1e3, f[1] / 1e3, f[3]);
  }
  std::printf("per optimizer update (%.0f an iteration): one all-reduce of %lld gradients + 5 statistics = %.1f kB a rank\n",
              t.updates / it, static_cast<long long>(t.parameters), 4.0 * (t.parameters + 5) / 1e3);
}

void run_bench(const BenchArgs& a, cli::RankJob& job) {
  ppo::PpoConfig base;
  if (!a.config.empty()) base = ppo::load_config(a.config);
  if (a.steps > 0) base.total_steps = a.steps;
  if (a.threads_opt->count()) base.threads = a.threads;
  if (a.torch_threads_opt->count()) base.torch_threads = a.torch_threads;
  for (const auto& s : a.sets) ppo::apply_override(base, s);
  ppo::validate(base);
  if (a.seeds <= 0 || a.eval_every <= 0) throw std::runtime_error("bench train: --seeds and --eval-every must be > 0");
  if (a.load != "both" && a.load != "idle" && a.load != "loaded")
    throw std::runtime_error("bench train: --load must be both, idle or loaded");
  const int W = job.world_size();
  const bool lead = job.rank() == 0, dp = a.data_parallel && job.comm();
  if (dp) ppo::rank_envs(base, W);  // refuses a split that does not divide, on every rank

  const auto t_db = std::chrono::steady_clock::now();
  const Database db = cli::rank_database(job, a.db, a.cache);
  const SearchIndex index(db);
  if (lead) {
    std::printf("database %016llx: %d frames (ready in %.1f s)\n", static_cast<unsigned long long>(db.id), db.frames,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t_db).count());
    const std::string ranks = W == 1 ? ""
                              : dp   ? ", data-parallel over " + std::to_string(W) + " ranks of " +
                                         std::to_string(base.num_envs / W) + " envs"
                                     : ", seeds spread over " + std::to_string(W) + " ranks";
    std::printf("config: %s, %d envs x %d steps, hidden %d %s, %d torch threads, budget %lld steps, eval %d episodes every %d it"
                "%s\n",
                base.env.c_str(), base.num_envs, base.rollout_steps, base.hidden, base.activation.c_str(), base.torch_threads,
                static_cast<long long>(base.total_steps), base.eval_episodes, a.eval_every, ranks.c_str());
    std::fflush(stdout);
  }

  // Idle, then with every other core busy (as when a build runs beside the training).
  auto measure = [&](const std::string& phase) {
    std::vector<SeedRun> runs;
    auto seed_config = [&](int k) {
      ppo::PpoConfig c = base;
      c.seed = base.seed + k;
      return c;
    };
    if (dp) {
      for (int k = 0; k < a.seeds; ++k) runs.push_back(run_seed(seed_config(k), db, index, a, job.comm()));
    } else {
      std::vector<SeedRun> own(static_cast<size_t>(a.seeds));  // the seeds this rank ran, whole
      const std::vector<std::string> texts = cli::spread_runs(job, "bench-train/" + phase + "/seed", a.seeds, [&](int k) {
        const SeedRun& r = own[static_cast<size_t>(k)] = run_seed(seed_config(k), db, index, a, nullptr);
        return nlohmann::json{r.hit_steps, r.hit_seconds, r.steps, r.seconds}.dump();
      });
      for (int k = 0; k < a.seeds; ++k) {
        if (k % W == job.rank()) {
          runs.push_back(own[static_cast<size_t>(k)]);
          continue;
        }
        if (texts[k].empty()) continue;  // another rank's seed, on a rank > 0
        const nlohmann::json j = nlohmann::json::parse(texts[k]);
        SeedRun r;
        r.hit_steps = j.at(0).get<int64_t>(), r.hit_seconds = j.at(1).get<double>();
        r.steps = j.at(2).get<int64_t>(), r.seconds = j.at(3).get<double>();
        runs.push_back(r);
      }
    }
    if (dp) print_traffic(runs, *job.comm());  // collective
    if (!lead) return;
    std::vector<double> solved_steps, solved_seconds, rates;
    int unsolved = 0;
    for (const SeedRun& r : runs) {
      rates.push_back(r.steps / r.seconds);
      if (r.hit_steps < 0) {
        ++unsolved;
        continue;
      }
      solved_steps.push_back(static_cast<double>(r.hit_steps));
      solved_seconds.push_back(r.hit_seconds);
    }
    if (!solved_steps.empty())
      std::printf("median over %zu solved seeds: %.0f steps, %.2f s training to 100%%  (%d of %d seeds unsolved)\n",
                  solved_steps.size(), median(solved_steps), median(solved_seconds), unsolved, a.seeds);
    else
      std::printf("no seed reached 100%%\n");
    double rollout = 0, update = 0;  // rank 0's own runs
    int iterations = 0;
    for (const SeedRun& r : runs) rollout += r.rollout, update += r.update, iterations += r.iterations;
    if (iterations > 0)
      std::printf("per iteration (rank 0's runs): %.3f s rollout, %.3f s update\n", rollout / iterations, update / iterations);
    std::printf("training throughput: median %.0f steps/s over the seeds (%d rank(s) x %d torch thread(s)%s)\n", median(rates),
                W, base.torch_threads, dp ? ", one run" : W > 1 ? ", a run each" : "");
  };
  const int busy = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  if (a.load != "loaded") {
    if (lead) std::printf("-- idle\n");
    measure("idle");
  }
  if (a.load != "idle") {
    if (lead) std::printf("-- loaded: %d other core(s) kept busy by spinning processes\n", busy);
    BusyCores load(busy);
    measure("loaded");
  }
  if (!lead) return;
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
  cmd->add_option("--seeds", a->seeds, "seeds (config seed, +1, ...)")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100));
  cmd->add_option("--steps", a->steps, "step budget per seed (default: the config's)")->check(mmrl::cli::in_range<int64_t>(1, ppo::kMaxTotalSteps));
  a->threads_opt = cmd->add_option("--threads", a->threads, "teacher worker threads (default: the config's)")
                       ->check(mmrl::cli::in_range<int>(1, ppo::kMaxThreads));
  a->torch_threads_opt = cmd->add_option("--torch-threads", a->torch_threads, "torch threads (default: the config's)")
                             ->check(mmrl::cli::in_range<int>(1, ppo::kMaxThreads));
  cmd->add_option("--eval-every", a->eval_every, "iterations between evaluations")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 1000000));
  cmd->add_flag("--full", a->full, "keep training after 100% (default: stop at the first)");
  cmd->add_flag("--data-parallel", a->data_parallel,
                "over ranks: each seed is one data-parallel run over all of them (default: seeds spread over the ranks)");
  cmd->add_option("--load", a->load, "both: idle, then with the other cores busy; or idle / loaded only")
      ->capture_default_str();
  cmd->add_option("--config", a->config, "JSON config")->check(CLI::ExistingFile);
  cmd->add_option("--set", a->sets, "override a config key: --set key=value");
  cmd->add_option("--db", a->db, "database file (default: synthesized seed 1, 4 min, mirrored; cached)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cli::add_dist_options(cmd, a->dist);
  cmd->callback([a] {
    cli::run_job(a->dist, a->data_parallel ? "bench-train-data-parallel" : "bench-train", [&](cli::RankJob& job) {
      run_bench(*a, job);
      job.finish();
    });
  });
});

}  // namespace
