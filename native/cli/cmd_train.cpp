// `mmrl train`: PPO on a task, with logs, checkpoints (--resume continues exactly), and at the
// end the exported policy.onnx evaluated on the fixed episodes through the ONNX evaluator.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/cli/train_ranks.h"
#include "native/eval/onnx_controller.h"
#include "native/onnx/onnx_export.h"
#include "native/eval/eval_report.h"
#include "native/ppo/progress.h"
#include "native/tasks/run_database.h"
#include "native/ppo/run_info.h"
#include "native/ppo/run_log.h"
#include "native/tasks/task_env.h"
#include "native/ppo/trainer.h"
#include "shared/io/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using namespace mmrl;

struct TrainArgs {
  std::string env = "plane", out, config, db, cache = "runs/.cache", init;
  int64_t steps = 0;
  uint64_t seed = 1;
  int threads = 2, torch_threads = 1;
  bool resume = false, quiet = false;
  bool no_hit_reward = false, no_curriculum = false;  // obstacle ablations
  std::vector<std::string> sets;
  cli::DistArgs dist;
  CLI::Option *steps_opt = nullptr, *seed_opt = nullptr, *threads_opt = nullptr, *torch_threads_opt = nullptr,
              *env_opt = nullptr;
};

void run_train(const TrainArgs& a, cli::RankJob& job) {
  if (job.rank() > 0) return cli::train_worker(job, a.db, a.cache);
  if (a.resume && !a.init.empty()) throw std::runtime_error("--init starts a new run from another's policy; it does not go with --resume");
  if (!a.init.empty() && !fs::exists(a.init)) throw std::runtime_error("--init: no checkpoint at " + a.init);
  fs::create_directories(a.out);
  // A write killed before its rename leaves "<file>.tmp": the file itself is intact, the temporary goes.
  for (const auto& e : fs::directory_iterator(a.out))
    if (e.is_regular_file() && e.path().extension() == ".tmp") fs::remove(e.path());
  const std::string checkpoint = a.out + "/checkpoint.pt";
  ppo::PpoConfig c;
  if (a.resume) {
    if (!fs::exists(checkpoint)) throw std::runtime_error("--resume: no checkpoint at " + checkpoint);
    if (!a.config.empty() || !a.sets.empty() || a.seed_opt->count() || a.env_opt->count() ||
        a.no_hit_reward || a.no_curriculum)
      throw std::runtime_error("--resume continues the saved config: only --steps and --threads/--torch-threads may be given");
    c = ppo::Trainer::checkpoint_config(checkpoint);
    if (a.steps_opt->count()) c.total_steps = a.steps;
    if (a.threads_opt->count()) c.threads = a.threads;  // allowed, but then the curve may differ in the last bits
    if (a.torch_threads_opt->count()) c.torch_threads = a.torch_threads;
  } else {
    if (!a.config.empty()) c = ppo::load_config(a.config);
    if (a.env_opt->count()) c.env = a.env;
    if (a.steps_opt->count()) c.total_steps = a.steps;
    if (a.seed_opt->count()) c.seed = a.seed;
    if (a.threads_opt->count()) c.threads = a.threads;
    if (a.torch_threads_opt->count()) c.torch_threads = a.torch_threads;
    for (const auto& s : a.sets) ppo::apply_override(c, s);
    if (a.no_hit_reward) c.hit_reward = false;
    if (a.no_curriculum) c.curriculum = false;
    ppo::validate(c);
  }
  io::write_file_atomic(a.out + "/config.json", ppo::to_json(c) + "\n");

  std::string db_file = a.db;
  if (a.resume && db_file.empty()) db_file = ppo::read_run_info(a.out).db_file;
  const Database db = tasks::run_database(db_file, a.cache);
  const SearchIndex index(db);
  ppo::RunInfo info{c.env, db_file, db.id, eval::process_command_line()};
  if (a.resume) {
    const ppo::RunInfo before = ppo::read_run_info(a.out);
    if (before.database_id != db.id) throw std::runtime_error("--resume: the database differs from the run's");
    info.command_line = before.command_line + " ; " + info.command_line;
  }
  if (!a.init.empty()) {
    // The policy to start from must have been trained on this database (its run.json says which).
    const fs::path init_dir = fs::path(a.init).parent_path();
    if (fs::exists(init_dir / "run.json") && ppo::read_run_info(init_dir.string()).database_id != db.id)
      throw std::runtime_error("--init: " + a.init + " was trained on another database");
  }
  ppo::write_run_info(a.out, info);
  cli::share_run(job, c, db_file, db.id);

  const int envs = job.comm() ? ppo::rank_envs(c, job.world_size()) : c.num_envs;
  ppo::Trainer trainer(c, tasks::make_task_batch(c.env, db, index, envs, ppo::task_options(c)), job.comm());
  if (a.resume) trainer.load_checkpoint(checkpoint);
  if (!a.init.empty()) trainer.init_from(a.init);
  trainer.synchronize();  // the other ranks take rank 0's state (no-op in one process)
  // A new run is resumable from its first moment: a kill before the first iteration's checkpoint
  // resumes from this one.
  if (!a.resume) trainer.save_checkpoint(checkpoint);
  std::fprintf(stderr, "train %s: %s, obs %d, %d envs x %d steps, %lld steps total, seed %llu, %d+%d threads, db %016llx\n",
               a.out.c_str(), c.env.c_str(), trainer.env().observation_size(), c.num_envs, c.rollout_steps,
               static_cast<long long>(c.total_steps), static_cast<unsigned long long>(c.seed), c.torch_threads, c.threads,
               static_cast<unsigned long long>(db.id));
  if (job.comm())
    std::fprintf(stderr, "  %d ranks x %d envs (master port %d)\n", job.world_size(), envs, job.comm()->port());

  ppo::RunLog log(a.out, a.resume ? trainer.iteration() : -1);
  ppo::Progress progress(c.total_steps, trainer.global_step());
  ppo::IterationStats last;
  last.steps = trainer.global_step();
  last.wall_seconds = trainer.wall_seconds();
  while (!trainer.finished()) {
    last = trainer.iterate();
    log.append(last);
    if (!a.quiet) progress.update(last);
    if (c.checkpoint_every > 0 && last.iteration % c.checkpoint_every == 0) trainer.save_checkpoint(checkpoint);
  }
  job.finish();  // the other ranks are done: rank 0 alone exports and evaluates
  trainer.save_checkpoint(checkpoint);
  progress.finish(last);

  auto eval_env = tasks::make_eval_batch(c.env, db, index, c.eval_episodes, ppo::task_options(c));
  onnx_policy::PolicyWeights w = trainer.policy_weights();
  w.meta.database_id = db.id;
  w.meta.command_line = info.command_line;
  const std::string policy_path = a.out + "/policy.onnx";
  onnx_policy::export_onnx(w, policy_path);

  const auto policy = onnx_policy::OnnxPolicy::load(policy_path);
  policy.check_compatible(c.env, eval_env->observation_layout_json(), db.id);
  const eval::EvalResult r =
      eval::evaluate(*eval_env, eval::onnx_controller(policy), c.eval_seed, eval_env->step_seconds());
  std::printf("wrote %s (%lld steps, %.1f s training)\n", policy_path.c_str(),
              static_cast<long long>(trainer.global_step()), trainer.wall_seconds());
  std::printf("%s", eval::format_eval("policy.onnx", r).c_str());
  io::write_file_atomic(a.out + "/eval.json", eval::eval_json("policy.onnx", r) + "\n");
}

mmrl::cli::Registrar reg("train", [](CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a PPO policy (writes log.csv/jsonl, checkpoint.pt, policy.onnx)");
  a->env_opt = cmd->add_option("--env", a->env, "task: plane or obstacles")->capture_default_str();
  a->steps_opt = cmd->add_option("--steps", a->steps, "total env steps (default: the config's)")->check(mmrl::cli::in_range<int64_t>(1, ppo::kMaxTotalSteps));
  a->seed_opt = cmd->add_option("--seed", a->seed, "seed (default: the config's)")->check(mmrl::cli::any_seed());
  cmd->add_option("--out", a->out, "run directory, e.g. runs/NAME")->required();
  cmd->add_option("--config", a->config, "JSON config (default: built-in = configs/plane.json)")->check(CLI::ExistingFile);
  cmd->add_flag("--resume", a->resume, "continue from OUT/checkpoint.pt");
  cmd->add_option("--init", a->init,
                  "fine-tune: start from this checkpoint's policy, normalizer and level (a new run: fresh optimizer and schedules)");
  a->threads_opt = cmd->add_option("--threads", a->threads, "teacher worker threads (default: the config's)")
                       ->check(mmrl::cli::in_range<int>(1, ppo::kMaxThreads));
  a->torch_threads_opt = cmd->add_option("--torch-threads", a->torch_threads,
                                         "torch threads (default: the config's, 1: see PpoConfig::torch_threads)")
                             ->check(mmrl::cli::in_range<int>(1, ppo::kMaxThreads));
  cmd->add_option("--db", a->db, "database file (default: synthesized seed 1, 4 min, mirrored; cached)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cmd->add_option("--set", a->sets, "override a config key: --set key=value (repeatable)");
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->add_flag("--no-hit-reward", a->no_hit_reward, "obstacles: reward exp(-|g|) only (ablation)");
  cmd->add_flag("--no-curriculum", a->no_curriculum, "obstacles: train at level 10 from the start (ablation)");
  cli::add_dist_options(cmd, a->dist);
  cmd->callback([a] { cli::run_job(a->dist, "train", [&](cli::RankJob& job) { run_train(*a, job); }); });
});

}  // namespace
