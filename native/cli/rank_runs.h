#pragma once
// Independent runs spread over the ranks of a job (experiment ablation, bench train --seeds):
// the runs need no collectives, so each rank trains its share on its own and hands rank 0 the
// figures through the job's store. With no job (one process) everything runs here.
#include <functional>
#include <string>
#include <vector>

#include "native/cli/rank_job.h"
#include "shared/db/database.h"

namespace mmrl::cli {

// The run database on every rank: rank 0 loads (or builds and caches) it first, then the others
// (so they read its cache instead of building it at once); a rank whose database differs stops the job.
Database rank_database(RankJob& job, const std::string& db_file, const std::string& cache);

// Runs run(j) for jobs j = 0..n-1, job j on rank j % world size. On rank 0 returns every job's
// result in job order; on the other ranks, only their own (the others empty).
std::vector<std::string> spread_runs(RankJob& job, const std::string& name, int n,
                                     const std::function<std::string(int)>& run);

}  // namespace mmrl::cli
