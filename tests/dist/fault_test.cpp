// Faults across ranks, with real processes (mmrl_toy_rank, toy_rank_main.cpp) on 127.0.0.1: a
// rank that is killed or never joins makes the other stop within the timeout (plus the watchdog's
// few seconds of grace) with a message that names it. The test itself never waits more than
// kLimit seconds for a rank: one still running then is killed and the test fails.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

const double kTimeout = 3;  // --dist-timeout of the ranks
// The contract: stopped within the timeout plus the watchdog's grace (5 s), here with 4 s to spare
// for a loaded machine. A behaviour bound, not a speed figure.
const double kDeadline = kTimeout + 5 + 4;
const double kLimit = 30;   // the test's own wait before it calls a rank hung

struct Rank {
  pid_t pid = -1;
  std::string err_file;
};

Rank start_rank(int rank, const std::string& port_file, int iterations, int die_after) {
  Rank r;
  r.err_file = "fault_test_rank" + std::to_string(rank) + "_" + std::to_string(getpid()) + ".err";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, r.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args = {MMRL_TOY_RANK, std::to_string(rank), port_file, std::to_string(kTimeout),
                                   std::to_string(iterations), std::to_string(die_after)};
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&r.pid, MMRL_TOY_RANK, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  REQUIRE(rc == 0);
  return r;
}

struct Ended {
  int status = 0;
  double seconds = 0;  // from `since`
  bool hung = false;
  std::string err;
};

// Waits for the rank to end, at most until kLimit seconds after `since`.
Ended wait_rank(const Rank& r, std::chrono::steady_clock::time_point since) {
  Ended e;
  while (true) {
    const pid_t got = waitpid(r.pid, &e.status, WNOHANG);
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    if (got == r.pid) break;
    if (e.seconds > kLimit) {
      e.hung = true;
      kill(r.pid, SIGKILL);
      waitpid(r.pid, &e.status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::ifstream in(r.err_file);
  e.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::remove(r.err_file.c_str());
  return e;
}

bool failed_exit(const Ended& e) { return WIFEXITED(e.status) && WEXITSTATUS(e.status) != 0; }

std::string port_file(const char* what) { return std::string("fault_test_") + what + "_" + std::to_string(getpid()) + ".port"; }

}  // namespace

TEST_CASE("the toy ranks train to the end together (the fault tests' baseline)", "[dist][fault]") {
  const std::string pf = port_file("ok");
  const auto t0 = std::chrono::steady_clock::now();
  const Rank r0 = start_rank(0, pf, 3, -1), r1 = start_rank(1, pf, 3, -1);
  const Ended e0 = wait_rank(r0, t0), e1 = wait_rank(r1, t0);
  std::remove(pf.c_str());
  INFO("rank 0: " << e0.err << "\nrank 1: " << e1.err);
  CHECK_FALSE(e0.hung);
  CHECK(WIFEXITED(e0.status));
  CHECK(WEXITSTATUS(e0.status) == 0);
  CHECK(WIFEXITED(e1.status));
  CHECK(WEXITSTATUS(e1.status) == 0);
}

TEST_CASE("a rank killed during training is reported by name, not waited for", "[dist][fault]") {
  const std::string pf = port_file("kill");
  const Rank r0 = start_rank(0, pf, 50, -1), r1 = start_rank(1, pf, 50, 2);  // rank 1: SIGKILL before iteration 3
  const Ended e1 = wait_rank(r1, std::chrono::steady_clock::now());
  const auto killed = std::chrono::steady_clock::now();
  CHECK(WIFSIGNALED(e1.status));
  const Ended e0 = wait_rank(r0, killed);
  std::remove(pf.c_str());
  INFO("rank 0 said: " << e0.err << "(" << e0.seconds << " s after rank 1 died)");
  CHECK_FALSE(e0.hung);
  CHECK(failed_exit(e0));
  CHECK(e0.err.find("rank 1") != std::string::npos);
  CHECK(e0.seconds < kDeadline);
}

TEST_CASE("a rank that never joins is named within the timeout", "[dist][fault]") {
  const std::string pf = port_file("absent");
  const Rank r0 = start_rank(0, pf, 3, -1);  // rank 1 is never started
  // Timed from when rank 0 serves the store (it wrote its port), not from loading libtorch.
  const auto spawned = std::chrono::steady_clock::now();
  while (!std::ifstream(pf) && std::chrono::steady_clock::now() - spawned < std::chrono::seconds(static_cast<int>(kLimit)))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const Ended e0 = wait_rank(r0, std::chrono::steady_clock::now());
  std::remove(pf.c_str());
  INFO("rank 0 said: " << e0.err << "(after " << e0.seconds << " s)");
  CHECK_FALSE(e0.hung);
  CHECK(failed_exit(e0));
  CHECK(e0.err.find("rank 1 never joined within 3 s") != std::string::npos);
  CHECK(e0.seconds >= kTimeout);
  CHECK(e0.seconds < kDeadline);
}

TEST_CASE("losing rank 0 (the master) stops the other rank with a message naming it", "[dist][fault]") {
  const std::string pf = port_file("master");
  const Rank r0 = start_rank(0, pf, 50, 2), r1 = start_rank(1, pf, 50, -1);
  const Ended e0 = wait_rank(r0, std::chrono::steady_clock::now());
  const auto killed = std::chrono::steady_clock::now();
  CHECK(WIFSIGNALED(e0.status));
  const Ended e1 = wait_rank(r1, killed);
  std::remove(pf.c_str());
  INFO("rank 1 said: " << e1.err << "(" << e1.seconds << " s after rank 0 died)");
  CHECK_FALSE(e1.hung);
  CHECK(failed_exit(e1));
  CHECK(e1.err.find("rank 0") != std::string::npos);
  CHECK(e1.seconds < kDeadline);
}
