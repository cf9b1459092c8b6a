#pragma once
// Where a subcommand runs: in one process; as N local ranks (--nproc N: this process is rank 0
// and starts ranks 1..N-1 as child processes with the same command line); or as one rank of a job
// over machines (--rank R --world-size W --master HOST:PORT, rank 0 serving the store at PORT).
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "native/ppo/distributed.h"

namespace mmrl::cli {

struct DistArgs {
  int nproc = 1;
  int rank = -1, world_size = 0;
  std::string master;
  double timeout = 60;
};

void add_dist_options(CLI::App* cmd, DistArgs& a);

class RankJob {
 public:
  RankJob(const DistArgs& a, const std::string& role);  // starts or joins the job
  ~RankJob();                                           // stops the local ranks still running
  RankJob(const RankJob&) = delete;
  RankJob& operator=(const RankJob&) = delete;

  const std::shared_ptr<ppo::Communicator>& comm() const { return comm_; }  // null: one process
  int rank() const { return comm_ ? comm_->rank() : 0; }
  int world_size() const { return comm_ ? comm_->world_size() : 1; }

  // Every rank, once its collective work is done: after it, ranks may exit in any order.
  void finish();
  // This rank failed: tell the others, stop the local ranks.
  void fail(const std::string& why) noexcept;
  // Rank 0 of a local job: waits for the local ranks to exit; throws naming one that failed.
  void wait_local_ranks();

 private:
  struct Children;
  void start_local_ranks(int nproc);
  std::shared_ptr<ppo::Communicator> comm_;
  std::shared_ptr<Children> children_;
};

// Runs body on this process's rank of the job; an exception on any rank stops the others (with
// its message) instead of leaving them waiting.
void run_job(const DistArgs& a, const std::string& role, const std::function<void(RankJob&)>& body);

}  // namespace mmrl::cli
