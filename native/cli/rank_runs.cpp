#include "native/cli/rank_runs.h"

#include <cstdio>
#include <stdexcept>

#include "native/tasks/run_database.h"

namespace mmrl::cli {

Database rank_database(RankJob& job, const std::string& db_file, const std::string& cache) {
  const auto& comm = job.comm();
  if (!comm) return tasks::run_database(db_file, cache);
  Database db;
  if (job.rank() == 0) db = tasks::run_database(db_file, cache);
  comm->barrier("rank-database/ready");
  if (job.rank() != 0) db = tasks::run_database(db_file, cache);
  const std::vector<double> id = {static_cast<double>(db.id >> 32), static_cast<double>(db.id & 0xffffffffu)};
  std::vector<double> all(2 * static_cast<size_t>(job.world_size()));
  comm->all_gather(id.data(), 2, all.data());
  for (int r = 1; r < job.world_size(); ++r)
    if (all[2 * r] != all[0] || all[2 * r + 1] != all[1]) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "rank %d's database differs from rank 0's %016llx (give every rank the same --db)", r,
                    static_cast<unsigned long long>(db.id));
      throw std::runtime_error(buf);
    }
  return db;
}

std::vector<std::string> spread_runs(RankJob& job, const std::string& name, int n,
                                     const std::function<std::string(int)>& run) {
  const int W = job.world_size(), R = job.rank();
  std::vector<std::string> out(static_cast<size_t>(n));
  for (int j = R; j < n; j += W) {
    out[j] = run(j);
    if (R != 0) job.comm()->put(name + "/" + std::to_string(j), out[j]);
  }
  if (R == 0)
    for (int j = 0; j < n; ++j)
      if (j % W != 0) out[j] = job.comm()->wait_get(name + "/" + std::to_string(j));
  return out;
}

}  // namespace mmrl::cli
