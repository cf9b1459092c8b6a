#pragma once
// Runs body(comm, rank) on ranks 0 and 1 of a job on 127.0.0.1 (two threads of this process,
// each with its own store connection and Gloo group; rank 0 serves the store on a free port).
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "native/ppo/distributed.h"

namespace mmrl::test {

using RankBody = std::function<void(const std::shared_ptr<ppo::Communicator>&, int rank)>;

inline ppo::DistConfig rank_config(int rank, int port, double timeout = 60) {
  ppo::DistConfig c;
  c.rank = rank;
  c.world_size = 2;
  c.master_host = "127.0.0.1";
  c.master_port = port;
  c.timeout_seconds = timeout;
  c.role = "test";
  return c;
}

inline void on_two_ranks(const RankBody& body) {
  auto comm0 = std::make_shared<ppo::Communicator>(rank_config(0, 0));
  std::exception_ptr errors[2];
  auto run = [&](std::shared_ptr<ppo::Communicator> comm, int rank) {
    try {
      comm->join();
      body(comm, rank);
      comm->finish();
    } catch (...) {
      errors[rank] = std::current_exception();
    }
  };
  std::thread other([&] {
    try {
      run(std::make_shared<ppo::Communicator>(rank_config(1, comm0->port())), 1);
    } catch (...) {
      errors[1] = std::current_exception();
    }
  });
  run(comm0, 0);
  other.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// Trainers made on two threads at once would race for torch's global generator (weights are
// initialized from it): tests make theirs under this lock.
inline std::mutex& construction_lock() {
  static std::mutex m;
  return m;
}

}  // namespace mmrl::test
