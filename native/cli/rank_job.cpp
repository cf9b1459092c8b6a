#include "native/cli/rank_job.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mmrl::cli {

void add_dist_options(CLI::App* cmd, DistArgs& a) {
  cmd->add_option("--nproc", a.nproc, "ranks on this machine (this process is rank 0 and starts the others)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--rank", a.rank, "this process's rank, with --world-size and --master (a job over machines)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--world-size", a.world_size, "ranks in the job")->check(CLI::Range(1, 65536));
  cmd->add_option("--master", a.master, "HOST:PORT where rank 0 serves the job's store (TCPStore)");
  cmd->add_option("--dist-timeout", a.timeout,
                  "seconds before a rank that never joined, stopped beating or stalls a collective stops the job")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 86400.0));
}

namespace {

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped";
}

// This process's command line (argv), read back from /proc.
std::vector<std::string> own_arguments() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string cur;
  for (char ch : all) {
    if (ch == '\0') args.push_back(cur), cur.clear();
    else cur += ch;
  }
  if (args.empty()) throw std::runtime_error("--nproc: cannot read this process's command line");
  return args;
}

}  // namespace

// The local ranks this process started: their pids and, once reaped, how they ended.
struct RankJob::Children {
  std::mutex mu;
  std::vector<pid_t> pids;
  std::vector<int> status;  // -1: running
  std::vector<bool> done;

  // Reaps whichever ended; returns a message naming one that failed, or "".
  std::string poll() {
    std::lock_guard<std::mutex> lock(mu);
    std::string failed;
    for (size_t k = 0; k < pids.size(); ++k) {
      if (!done[k]) {
        int st = 0;
        if (waitpid(pids[k], &st, WNOHANG) == pids[k]) done[k] = true, status[k] = st;
      }
      if (done[k] && status[k] != 0 && failed.empty())
        failed = "rank " + std::to_string(k + 1) + " (pid " + std::to_string(pids[k]) + ") " + describe(status[k]);
    }
    return failed;
  }

  void stop() noexcept {
    std::lock_guard<std::mutex> lock(mu);
    for (size_t k = 0; k < pids.size(); ++k)
      if (!done[k]) kill(pids[k], SIGTERM);
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < pids.size(); ++k) {
      while (!done[k]) {
        int st = 0;
        if (waitpid(pids[k], &st, WNOHANG) == pids[k]) {
          done[k] = true, status[k] = st;
          break;
        }
        if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(3)) kill(pids[k], SIGKILL);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }
};

RankJob::RankJob(const DistArgs& a, const std::string& role) {
  const bool explicit_rank = a.rank >= 0 || a.world_size > 0 || !a.master.empty();
  if (a.nproc > 1 && explicit_rank)
    throw std::runtime_error("--nproc starts local ranks itself: it does not go with --rank/--world-size/--master");
  ppo::DistConfig c;
  c.role = role;
  c.timeout_seconds = a.timeout;
  if (a.nproc > 1) {
    c.rank = 0;
    c.world_size = a.nproc;
    c.master_host = "127.0.0.1";
    c.master_port = 0;  // any free port: the children are told which
  } else if (explicit_rank) {
    if (a.rank < 0 || a.world_size <= 0 || a.master.empty())
      throw std::runtime_error("a job over machines needs all of --rank, --world-size and --master HOST:PORT");
    c.rank = a.rank;
    c.world_size = a.world_size;
    ppo::parse_master(a.master, c.master_host, c.master_port);
    if (c.world_size == 1) return;  // a job of one: the one-process path
  } else {
    return;
  }
  comm_ = std::make_shared<ppo::Communicator>(c);
  try {
    if (a.nproc > 1) start_local_ranks(a.nproc);
    comm_->join();
  } catch (...) {
    if (children_) children_->stop();
    throw;
  }
}

// Ranks 1..nproc-1: this program again, with this command line (less --nproc) and the rank's place.
void RankJob::start_local_ranks(int nproc) {
  std::vector<std::string> base;
  const std::vector<std::string> own = own_arguments();
  for (size_t k = 1; k < own.size(); ++k) {
    if (own[k] == "--nproc") { ++k; continue; }
    if (own[k].rfind("--nproc=", 0) == 0) continue;
    base.push_back(own[k]);
  }
  children_ = std::make_shared<Children>();
  for (int r = 1; r < nproc; ++r) {
    std::vector<std::string> args = {own[0]};
    args.insert(args.end(), base.begin(), base.end());
    for (const std::string& s : {std::string("--rank"), std::to_string(r), std::string("--world-size"),
                                 std::to_string(nproc), std::string("--master"),
                                 "127.0.0.1:" + std::to_string(comm_->port())})
      args.push_back(s);
    std::vector<char*> argv;
    for (std::string& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::fflush(stdout), std::fflush(stderr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("--nproc: cannot start rank " + std::to_string(r));
    if (pid == 0) {
      execv("/proc/self/exe", argv.data());
      _exit(127);
    }
    std::lock_guard<std::mutex> lock(children_->mu);
    children_->pids.push_back(pid);
    children_->status.push_back(-1);
    children_->done.push_back(false);
  }
  std::shared_ptr<Children> kids = children_;
  comm_->set_local_check([kids] { return kids->poll(); });
}

RankJob::~RankJob() {
  if (children_) children_->stop();
}

void RankJob::finish() {
  if (comm_) comm_->finish();
}

void RankJob::fail(const std::string& why) noexcept {
  if (comm_) comm_->abort(why);
  if (children_) children_->stop();
}

void RankJob::wait_local_ranks() {
  if (!children_) return;
  const size_t n = children_->pids.size();  // fixed once the job started
  for (size_t k = 0; k < n; ++k) {
    int st = 0;
    const pid_t pid = children_->pids[k];
    const bool reaped = waitpid(pid, &st, 0) == pid;  // else the watchdog's poll reaped it
    std::lock_guard<std::mutex> lock(children_->mu);
    if (reaped) children_->done[k] = true, children_->status[k] = st;
  }
  const std::string failed = children_->poll();
  if (!failed.empty()) throw std::runtime_error(failed);
}

void run_job(const DistArgs& a, const std::string& role, const std::function<void(RankJob&)>& body) {
  RankJob job(a, role);
  try {
    body(job);
    job.wait_local_ranks();
  } catch (const std::exception& e) {
    job.fail(e.what());
    throw;
  }
}

}  // namespace mmrl::cli
