// One rank of a 2-rank toy training job, as its own process, for the fault tests
// (fault_test.cpp): it can kill itself with SIGKILL after some iterations, as a rank lost to a
// crash or the OOM killer. Prints "error: ..." and exits 1 when the job stops on a fault,
// "done" and exits 0 when it trains to the end.
//
//   mmrl_toy_rank RANK PORT_FILE TIMEOUT_S ITERATIONS [DIE_AFTER]
// Rank 0 serves the store on a free port and writes it to PORT_FILE; rank 1 reads it from there.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "native/ppo/trainer.h"
#include "seeded_toy_env.h"

using namespace mmrl;

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s RANK PORT_FILE TIMEOUT_S ITERATIONS [DIE_AFTER]\n", argv[0]);
    return 2;
  }
  const int rank = std::atoi(argv[1]);
  const std::string port_file = argv[2];
  const double timeout = std::atof(argv[3]);
  const int iterations = std::atoi(argv[4]);
  const int die_after = argc > 5 ? std::atoi(argv[5]) : -1;
  try {
    ppo::DistConfig dc;
    dc.rank = rank;
    dc.world_size = 2;
    dc.timeout_seconds = timeout;
    dc.role = "toy";
    if (rank == 0) {
      dc.master_port = 0;
    } else {  // the port file appears once rank 0 serves
      int port = 0;
      while (port == 0) {
        std::ifstream in(port_file);
        if (!(in >> port)) port = 0, std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      dc.master_port = port;
    }
    auto comm = std::make_shared<ppo::Communicator>(dc);
    if (rank == 0) {
      std::ofstream(port_file + ".tmp") << comm->port() << "\n";
      std::rename((port_file + ".tmp").c_str(), port_file.c_str());
    }
    comm->join();
    ppo::PpoConfig c;
    c.num_envs = 8;
    c.rollout_steps = 20;
    c.hidden = 16;
    c.threads = 1;
    c.total_steps = static_cast<int64_t>(c.num_envs) * c.rollout_steps * iterations;
    ppo::Trainer trainer(c, std::make_unique<test::SeededToyEnv>(ppo::rank_envs(c, 2)), comm);
    for (int k = 0; !trainer.finished(); ++k) {
      if (k == die_after) kill(getpid(), SIGKILL);
      trainer.iterate();
    }
    comm->finish();
    std::printf("done\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    std::fflush(stderr);
    return 1;
  }
}
