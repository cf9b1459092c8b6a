#include "native/cli/train_ranks.h"

#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "native/ppo/trainer.h"
#include "native/tasks/run_database.h"
#include "native/tasks/task_env.h"

namespace mmrl::cli {

void share_run(RankJob& job, const ppo::PpoConfig& config, const std::string& db_file, uint64_t db_id) {
  if (!job.comm()) return;
  ppo::rank_envs(config, job.world_size());  // refuses a split that does not divide, before anyone waits on it
  const nlohmann::json run = {{"config", ppo::to_json(config)}, {"db_file", db_file}, {"db_id", db_id}};
  job.comm()->put("train/run", run.dump());
}

void train_worker(RankJob& job, const std::string& db_arg, const std::string& cache) {
  const nlohmann::json run = nlohmann::json::parse(job.comm()->wait_get("train/run"));
  const ppo::PpoConfig c = ppo::config_from_json(run.at("config").get<std::string>());
  const std::string db_file = db_arg.empty() ? run.at("db_file").get<std::string>() : db_arg;
  const Database db = tasks::run_database(db_file, cache);
  const uint64_t want = run.at("db_id").get<uint64_t>();
  if (db.id != want) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "rank %d: database %016llx differs from rank 0's %016llx (give every rank the same --db)",
                  job.rank(), static_cast<unsigned long long>(db.id), static_cast<unsigned long long>(want));
    throw std::runtime_error(buf);
  }
  const SearchIndex index(db);
  ppo::Trainer trainer(c, tasks::make_task_batch(c.env, db, index, ppo::rank_envs(c, job.world_size()),
                                                 ppo::task_options(c)),
                       job.comm());
  trainer.synchronize();
  while (!trainer.finished()) trainer.iterate();
  job.finish();
}

}  // namespace mmrl::cli
