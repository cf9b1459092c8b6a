// `mmrl bench env`: environment-only throughput (no learning): plane envs stepped through a
// VecEnv with random actions and with baseline-controller actions, on one core.
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/anim/rng.h"
#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
// The `bench` parent belongs to the search CLI; until its header exists this command stays out.
#if __has_include("native/cli/bench_app.h")
#include "native/cli/bench_app.h"
#define MMRL_HAVE_BENCH_APP 1
#endif
#include "shared/db/database_sources.h"
#include "shared/env/baseline.h"
#include "shared/env/plane_env.h"
#include "shared/env/vec_env.h"

namespace {

struct Options {
  int envs = 64;
  int steps = 200;
  double minutes = 3.0;
  uint64_t seed = 1;
  std::string db_path;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Figures {
  double seconds = 0, policy_seconds = 0;
  int episodes = 0, successes = 0, invalid = 0;
};

// One VecEnv run; `policy` fills the n x 12 actions (timed separately from the env).
template <class Policy>
Figures run(const mmrl::Database& db, const mmrl::SearchIndex& index, const Options& o, Policy policy) {
  std::vector<std::unique_ptr<mmrl::Env>> envs;
  for (int i = 0; i < o.envs; ++i) envs.push_back(std::make_unique<mmrl::PlaneEnv>(db, index));
  mmrl::VecEnv vec(std::move(envs), index, o.seed);
  std::vector<float> obs(static_cast<size_t>(o.envs) * vec.observation_size());
  std::vector<float> actions(static_cast<size_t>(o.envs) * mmrl::ActionLayout::kSize);
  std::vector<mmrl::StepInfo> infos(o.envs);
  vec.reset(obs.data());
  Figures f;
  const auto t0 = Clock::now();
  for (int t = 0; t < o.steps; ++t) {
    const auto p0 = Clock::now();
    policy(vec, obs.data(), actions.data());
    f.policy_seconds += seconds_since(p0);
    vec.step(actions.data(), obs.data(), infos.data());
  }
  f.seconds = seconds_since(t0);
  f.episodes = vec.episodes();
  f.successes = vec.successes();
  f.invalid = vec.invalid_actions();
  return f;
}

void print(const char* name, const Options& o, const Figures& f) {
  const double steps = static_cast<double>(o.envs) * o.steps;
  const double env_seconds = f.seconds - f.policy_seconds;
  std::printf("%-9s %10.0f env steps/s per core (env only %.0f; %.2f us/step; policy %.2f us/step)  "
              "episodes %d, success %.1f%%, invalid %d\n",
              name, steps / f.seconds, steps / env_seconds, 1e6 * env_seconds / steps, 1e6 * f.policy_seconds / steps,
              f.episodes, f.episodes ? 100.0 * f.successes / f.episodes : 0.0, f.invalid);
}

void bench_env(const Options& o) {
  if (o.envs <= 0) throw std::invalid_argument("--envs must be > 0");
  if (o.steps <= 0) throw std::invalid_argument("--steps must be > 0");
  const auto b0 = Clock::now();
  mmrl::Database db = o.db_path.empty() ? mmrl::build_default_database(o.seed, o.minutes, true)
                                        : mmrl::load_database(o.db_path);
  mmrl::SearchIndex index(db);
  char source[64];
  std::snprintf(source, sizeof(source), "%.1f min synthesized, mirrored", o.minutes);
  std::printf("database: %d frames (%s), built/loaded with index in %.1f s\n", db.frames,
              o.db_path.empty() ? source : o.db_path.c_str(), seconds_since(b0));
  std::printf("plane envs: %d, vec steps: %d, step 0.2 s, fast path, 1 search thread\n", o.envs, o.steps);

  std::mt19937_64 rng(o.seed);
  mmrl::rng::Normal normal;
  print("random", o, run(db, index, o, [&](mmrl::VecEnv& vec, const float*, float* a) {
          for (size_t i = 0; i < static_cast<size_t>(vec.size()) * mmrl::ActionLayout::kSize; ++i) a[i] = normal(rng);
        }));
  const mmrl::BaselineConfig config;
  print("baseline", o, run(db, index, o, [&](mmrl::VecEnv& vec, const float*, float* a) {
          for (int i = 0; i < vec.size(); ++i) {
            auto& env = static_cast<mmrl::PlaneEnv&>(vec.env(i));
            mmrl::baseline_action(env.matcher(), env.goal(), config, a + i * mmrl::ActionLayout::kSize);
          }
        }));
}

#ifdef MMRL_HAVE_BENCH_APP
mmrl::cli::Registrar reg("bench_env", [](CLI::App& app) {
  auto opts = std::make_shared<Options>();
  CLI::App* bench = mmrl::cli::bench_app(app);
  CLI::App* cmd = bench->add_subcommand("env", "Environment-only throughput (steps/s per core), random and baseline actions");
  cmd->add_option("--envs", opts->envs, "environments stepped together")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 4096));
  cmd->add_option("--steps", opts->steps, "vectorized steps per run")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 10000000));
  cmd->add_option("--minutes", opts->minutes, "minutes of synthesized data for the default database")
      ->capture_default_str()->check(mmrl::cli::in_range<double>(0.05, 600.0));
  cmd->add_option("--seed", opts->seed, "database and env seed")->capture_default_str()->check(mmrl::cli::any_seed());
  cmd->add_option("--db", opts->db_path, "database file (default: synthesize one)");
  cmd->callback([opts] { bench_env(*opts); });
});
#endif

}  // namespace
