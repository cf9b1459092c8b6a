#pragma once
// `mmrl train` over ranks: rank 0 runs the command as in one process and shares the run (config,
// database) with the other ranks, which train beside it and write nothing.
#include <cstdint>
#include <string>

#include "native/cli/rank_job.h"
#include "native/ppo/ppo_config.h"

namespace mmrl::cli {

// Rank 0: the run's config and database for the other ranks (after it has loaded the database,
// so local ranks then read the cached default instead of building it at the same time).
void share_run(RankJob& job, const ppo::PpoConfig& config, const std::string& db_file, uint64_t db_id);

// Ranks > 0: receive the run, load the same database (db_arg if given, else rank 0's file or
// default), train in step with rank 0, finish.
void train_worker(RankJob& job, const std::string& db_arg, const std::string& cache);

}  // namespace mmrl::cli
