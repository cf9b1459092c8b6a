#pragma once
// The ranks of one job on libtorch's c10d: a TCPStore served by rank 0 for the rendezvous and small
// messages, ProcessGroupGloo for the collectives, and a watchdog that names a rank that stopped
// (its heartbeat in the store stands still, it posted an error, or the store went away with rank 0),
// so no rank waits for a dead one longer than the timeout. c10d stays inside distributed.cpp.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace mmrl::ppo {

struct DistConfig {
  int rank = 0;
  int world_size = 1;
  std::string master_host = "127.0.0.1";  // where rank 0 serves the store
  int master_port = 29500;                // rank 0 with 0: any free port (Communicator::port)
  double timeout_seconds = 60;            // joining, a still heartbeat, one collective
  std::string role = "train";             // what the job runs: every rank must run the same
};

// "HOST:PORT" (PORT 1..65535) into host and port; throws on anything else.
void parse_master(const std::string& text, std::string& host, int& port);

class Communicator {
 public:
  // Rank 0 starts serving the store at once; the others connect (retrying up to the timeout).
  explicit Communicator(const DistConfig& config);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  // Waits until every rank has joined (the error names the ones that did not within the timeout),
  // checks they run the same role, builds the Gloo group and starts the heartbeat watchdog.
  void join();
  int rank() const;
  int world_size() const;
  int port() const;  // the store's port
  const DistConfig& config() const;

  // Collectives (every rank calls them in the same order). Sums are the same bits on every rank.
  void all_reduce_sum(float* data, int64_t n);
  void all_reduce_sum(double* data, int64_t n);
  void all_gather(const double* mine, int64_t n, double* all);  // all: world_size * n, in rank order
  void all_gather(const float* mine, int64_t n, float* all);
  void broadcast(std::string& bytes, int root = 0);            // every rank ends with root's bytes

  // Through the store, without a time limit as long as every rank's heartbeat goes on
  // (ranks may be far apart, e.g. one building the database while another waits).
  void barrier(const std::string& name);
  void put(const std::string& key, const std::string& value);
  std::string wait_get(const std::string& key);

  // Tells the other ranks this one stops with an error (their watchdog reports it at once).
  void abort(const std::string& why) noexcept;
  // The end of the job: a barrier, then the watchdog stops, so ranks may exit in any order.
  void finish();

  // The local launcher's check (has a child rank exited?), called by the watchdog and while
  // joining: returns a message naming a lost rank, or "".
  void set_local_check(std::function<std::string()> check);

  // What this rank handed to collectives so far, and the time it spent in them (waits included).
  int64_t payload_bytes() const;
  int64_t collective_calls() const;
  double collective_seconds() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // shared with the watchdog thread, which may outlive a failed job
};

}  // namespace mmrl::ppo
