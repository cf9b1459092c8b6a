#include "native/ppo/distributed.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <torch/torch.h>
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

namespace mmrl::ppo {
namespace {

using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;
const char* const kAbortKey = "mmrl/abort";

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
Ms to_ms(double seconds) { return Ms(static_cast<int64_t>(std::ceil(seconds * 1000.0))); }
std::vector<uint8_t> to_bytes(const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); }
std::string to_string(const std::vector<uint8_t>& v) { return std::string(v.begin(), v.end()); }
std::string hb_key(int rank) { return "mmrl/heartbeat/" + std::to_string(rank); }
std::string join_key(int rank) { return "mmrl/join/" + std::to_string(rank); }

// c10d's messages carry a C++ backtrace: the first line says what happened.
std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

bool is_loopback(const std::string& host) {
  return host == "localhost" || host.rfind("127.", 0) == 0 || host == "::1";
}

// The address this machine reaches `host` from (a UDP "connect" sends nothing): the one Gloo
// must listen on so the other machines reach it too.
std::string local_address_towards(const std::string& host, int port) {
  addrinfo hints{}, *res = nullptr;
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res) != 0 || !res)
    throw std::runtime_error("cannot resolve the master host '" + host + "'");
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  std::string out;
  sockaddr_in local{};
  socklen_t len = sizeof local;
  if (fd >= 0 && connect(fd, res->ai_addr, res->ai_addrlen) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&local), &len) == 0) {
    char buf[INET_ADDRSTRLEN];
    if (inet_ntop(AF_INET, &local.sin_addr, buf, sizeof buf)) out = buf;
  }
  if (fd >= 0) close(fd);
  freeaddrinfo(res);
  if (out.empty()) throw std::runtime_error("cannot find this machine's address towards '" + host + "'");
  return out;
}

}  // namespace

void parse_master(const std::string& text, std::string& host, int& port) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw std::runtime_error("--master expects HOST:PORT, got '" + text + "'");
  const std::string p = text.substr(colon + 1);
  if (p.find_first_not_of("0123456789") != std::string::npos || p.size() > 5 || std::stoi(p) < 1 || std::stoi(p) > 65535)
    throw std::runtime_error("--master: port must be 1..65535, got '" + p + "'");
  host = text.substr(0, colon);
  port = std::stoi(p);
}

struct Communicator::Impl {
  DistConfig cfg;
  c10::intrusive_ptr<c10d::TCPStore> store;  // the main thread's connection (rank 0: it serves it)
  c10::intrusive_ptr<c10d::ProcessGroupGloo> pg;
  int port = 0;
  double period = 0.25;  // heartbeat
  std::thread watchdog;
  std::atomic<bool> stop{false}, suspect{false}, self_aborted{false}, finished{false};

  mutable std::mutex mu;  // guards what follows
  std::string lost;       // set once: which rank stopped, and how we know
  Clock::time_point lost_at;
  std::function<std::string()> local_check;

  int64_t payload = 0, calls = 0;
  double comm_seconds = 0;

  ~Impl() {
    // After a loss a collective may hang in its destructor: leave the group to the process's end.
    if (!lost_message().empty()) (void)pg.release();
  }

  std::string lost_message() const {
    std::lock_guard<std::mutex> lock(mu);
    return lost;
  }
  void declare(const std::string& why) {
    std::lock_guard<std::mutex> lock(mu);
    if (!lost.empty()) return;
    lost = why;
    lost_at = Clock::now();
  }
  void throw_if_lost() const {
    const std::string m = lost_message();
    if (!m.empty()) throw std::runtime_error(m);
  }
  std::string where() const { return cfg.master_host + ":" + std::to_string(port); }
  std::string rank_name() const { return "rank " + std::to_string(cfg.rank) + " of " + std::to_string(cfg.world_size); }

  c10::intrusive_ptr<c10d::TCPStore> connect(bool server) const {
    c10d::TCPStoreOptions o;
    o.port = static_cast<uint16_t>(server ? cfg.master_port : port);
    o.isServer = server;
    o.waitWorkers = false;
    o.timeout = to_ms(cfg.timeout_seconds);
    return c10::make_intrusive<c10d::TCPStore>(cfg.master_host, o);
  }

  // The watchdog: beats, watches the others' beats, the abort key and the local check. After a
  // loss it gives the main thread a grace period to stop on its own (a collective blocked on a
  // stopped peer would wait for Gloo's timeout), then ends the process.
  static void watch(std::shared_ptr<Impl> self) {
    Impl& m = *self;
    const int W = m.cfg.world_size;
    const double grace = std::min(5.0, m.cfg.timeout_seconds);
    const double quick = std::max(2.0, 8 * m.period);  // after a failed collective
    std::vector<int64_t> count(W, -1);
    std::vector<Clock::time_point> changed(W, Clock::now());
    c10::intrusive_ptr<c10d::TCPStore> client;
    try {
      client = m.connect(false);
    } catch (const std::exception& e) {
      m.declare("lost rank 0 (the master at " + m.where() + "): " + first_line(e.what()));
    }
    bool acked = false;
    while (true) {
      const std::string lost = m.lost_message();
      if (!lost.empty()) {
        if (m.stop && m.finished) return;
        if (seconds_between(m.lost_at, Clock::now()) > grace) {
          std::fprintf(stderr, "mmrl: error: %s (%s stops)\n", lost.c_str(), m.rank_name().c_str());
          std::fflush(stderr);
          std::_Exit(1);
        }
        std::this_thread::sleep_for(Ms(50));
        continue;
      }
      if (m.stop) return;
      const auto now = Clock::now();
      try {
        client->add(hb_key(m.cfg.rank), 1);
        for (int r = 0; r < W; ++r) {
          if (r == m.cfg.rank) continue;
          const int64_t v = client->add(hb_key(r), 0);
          if (v != count[r]) count[r] = v, changed[r] = now;
        }
        if (!m.self_aborted && client->check({kAbortKey})) {
          const std::string why = to_string(client->get(kAbortKey));
          if (!acked) client->add(std::string(kAbortKey) + "/ack", 1), acked = true;
          m.declare(why);
        }
      } catch (const std::exception& e) {
        if (m.stop) return;
        m.declare(m.cfg.rank == 0 ? "the store stopped answering: " + first_line(e.what())
                                  : "lost rank 0 (the master at " + m.where() + " stopped answering)");
      }
      const double limit = m.suspect ? quick : m.cfg.timeout_seconds;
      for (int r = 0; r < W; ++r)
        if (r != m.cfg.rank && seconds_between(changed[r], now) > limit) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "rank %d stopped: no heartbeat for %.1f s", r, seconds_between(changed[r], now));
          m.declare(buf);
        }
      std::function<std::string()> check;
      {
        std::lock_guard<std::mutex> lock(m.mu);
        check = m.local_check;
      }
      if (check) {
        const std::string why = check();
        if (!why.empty()) m.declare(why);
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(m.period));
    }
  }

  // A collective failed (a peer's sockets closed, or Gloo's timeout): the watchdog now calls a
  // rank whose heartbeat stands still for a short while lost; wait for its verdict.
  [[noreturn]] void failed(const char* what, const std::string& error) {
    suspect = true;
    const auto t0 = Clock::now();
    while (seconds_between(t0, Clock::now()) < cfg.timeout_seconds + 1.0) {
      const std::string m = lost_message();
      if (!m.empty()) throw std::runtime_error(m + " (" + rank_name() + ", during " + what + ")");
      std::this_thread::sleep_for(Ms(20));
    }
    throw std::runtime_error(std::string(what) + " failed on " + rank_name() + " though every rank's heartbeat goes on: " +
                             first_line(error));
  }

  template <class Start>
  void run(const char* what, int64_t bytes, Start&& start) {
    if (!pg) throw std::logic_error("Communicator: join() before collectives");
    throw_if_lost();
    const auto t0 = Clock::now();
    try {
      start()->wait();
    } catch (const std::exception& e) {
      failed(what, e.what());
    }
    std::lock_guard<std::mutex> lock(mu);
    comm_seconds += seconds_between(t0, Clock::now());
    payload += bytes;
    calls += 1;
  }

  // Polls the store (so the watchdog's verdicts and the local check stop the wait).
  template <class Done>
  void wait_for(Done&& done) {
    int sleep_ms = 1;
    while (true) {
      throw_if_lost();
      try {
        if (done()) return;
      } catch (const std::exception& e) {
        throw_if_lost();
        throw std::runtime_error("lost rank 0 (the master at " + where() + "): " + first_line(e.what()));
      }
      std::this_thread::sleep_for(Ms(sleep_ms));
      sleep_ms = std::min(50, sleep_ms * 2);
    }
  }
};

Communicator::Communicator(const DistConfig& config) : impl_(std::make_shared<Impl>()) {
  Impl& m = *impl_;
  m.cfg = config;
  if (config.world_size < 1) throw std::runtime_error("--world-size must be >= 1");
  if (config.rank < 0 || config.rank >= config.world_size)
    throw std::runtime_error("--rank must be in 0.." + std::to_string(config.world_size - 1) + ", got " +
                             std::to_string(config.rank));
  if (!(config.timeout_seconds > 0)) throw std::runtime_error("--dist-timeout must be > 0");
  if (config.rank != 0 && config.master_port <= 0) throw std::runtime_error("--master needs a port");
  m.period = std::clamp(config.timeout_seconds / 20.0, 0.05, 0.25);
  m.port = config.master_port;
  try {
    m.store = m.connect(config.rank == 0);
  } catch (const std::exception& e) {
    if (config.rank == 0)
      throw std::runtime_error("rank 0 cannot serve the store on port " + std::to_string(config.master_port) + ": " +
                               first_line(e.what()));
    throw std::runtime_error("rank " + std::to_string(config.rank) + " cannot reach the master at " + m.where() +
                             " within " + std::to_string(static_cast<int>(config.timeout_seconds)) +
                             " s (is rank 0 running there?)");
  }
  m.port = m.store->getPort();
}

Communicator::~Communicator() {
  Impl& m = *impl_;
  m.stop = true;
  if (!m.watchdog.joinable()) return;
  // After a loss the watchdog stays armed until the process ends (see Impl::watch).
  if (m.lost_message().empty()) m.watchdog.join();
  else m.watchdog.detach();
}

void Communicator::join() {
  Impl& m = *impl_;
  const int R = m.cfg.rank, W = m.cfg.world_size;
  const auto t0 = Clock::now();
  if (m.store->add(join_key(R) + "/count", 1) > 1)
    throw std::runtime_error("rank " + std::to_string(R) + " joined twice: two processes were given --rank " +
                             std::to_string(R));
  m.store->set(join_key(R), to_bytes(m.cfg.role));
  while (true) {
    std::vector<int> missing;
    for (int r = 0; r < W; ++r)
      if (!m.store->check({join_key(r)})) missing.push_back(r);
    if (missing.empty()) break;
    std::function<std::string()> check;
    {
      std::lock_guard<std::mutex> lock(m.mu);
      check = m.local_check;
    }
    if (check) {
      const std::string why = check();
      if (!why.empty()) throw std::runtime_error(why);
    }
    if (m.store->check({kAbortKey})) throw std::runtime_error(to_string(m.store->get(kAbortKey)));
    if (seconds_between(t0, Clock::now()) > m.cfg.timeout_seconds) {
      std::string names;
      for (int r : missing) names += (names.empty() ? "" : ", ") + std::to_string(r);
      throw std::runtime_error((missing.size() == 1 ? "rank " : "ranks ") + names + " never joined within " +
                               std::to_string(static_cast<int>(m.cfg.timeout_seconds)) + " s (master " + m.where() +
                               ", world size " + std::to_string(W) + ")");
    }
    std::this_thread::sleep_for(Ms(50));
  }
  const std::string role0 = to_string(m.store->get(join_key(0)));
  if (role0 != m.cfg.role)
    throw std::runtime_error("rank " + std::to_string(R) + " runs '" + m.cfg.role + "' but rank 0 runs '" + role0 + "'");

  auto options = c10d::ProcessGroupGloo::Options::create(to_ms(m.cfg.timeout_seconds));
  if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"); ifname && *ifname)
    options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(ifname));
  else if (is_loopback(m.cfg.master_host))
    options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
  else
    options->devices.push_back(
        c10d::ProcessGroupGloo::createDeviceForHostname(local_address_towards(m.cfg.master_host, m.port)));
  options->threads = 1;
  try {
    m.pg = c10::make_intrusive<c10d::ProcessGroupGloo>(c10::make_intrusive<c10d::PrefixStore>("gloo", m.store), R, W,
                                                       options);
  } catch (const std::exception& e) {
    throw std::runtime_error(m.rank_name() + ": the Gloo group did not form: " + first_line(e.what()));
  }
  m.watchdog = std::thread(&Impl::watch, impl_);
}

int Communicator::rank() const { return impl_->cfg.rank; }
int Communicator::world_size() const { return impl_->cfg.world_size; }
int Communicator::port() const { return impl_->port; }
const DistConfig& Communicator::config() const { return impl_->cfg; }

void Communicator::all_reduce_sum(float* data, int64_t n) {
  impl_->run("all-reduce", n * 4, [&] {
    std::vector<at::Tensor> t{torch::from_blob(data, {n}, torch::kFloat32)};
    return impl_->pg->allreduce(t);
  });
}

void Communicator::all_reduce_sum(double* data, int64_t n) {
  impl_->run("all-reduce", n * 8, [&] {
    std::vector<at::Tensor> t{torch::from_blob(data, {n}, torch::kFloat64)};
    return impl_->pg->allreduce(t);
  });
}

namespace {
// Gloo's all-gather writes each rank's part into its own output tensor: views of `all`.
template <class T>
void gather_views(const T* mine, int64_t n, T* all, int W, c10::ScalarType type,
                  std::vector<std::vector<at::Tensor>>& out, std::vector<at::Tensor>& in) {
  in = {torch::from_blob(const_cast<T*>(mine), {n}, type)};
  out.assign(1, {});
  for (int r = 0; r < W; ++r) out[0].push_back(torch::from_blob(all + r * n, {n}, type));
}
}  // namespace

void Communicator::all_gather(const double* mine, int64_t n, double* all) {
  std::vector<std::vector<at::Tensor>> out;
  std::vector<at::Tensor> in;
  impl_->run("all-gather", n * 8, [&] {
    gather_views(mine, n, all, world_size(), torch::kFloat64, out, in);
    return impl_->pg->allgather(out, in);
  });
}

void Communicator::all_gather(const float* mine, int64_t n, float* all) {
  std::vector<std::vector<at::Tensor>> out;
  std::vector<at::Tensor> in;
  impl_->run("all-gather", n * 4, [&] {
    gather_views(mine, n, all, world_size(), torch::kFloat32, out, in);
    return impl_->pg->allgather(out, in);
  });
}

void Communicator::broadcast(std::string& bytes, int root) {
  int64_t size = rank() == root ? static_cast<int64_t>(bytes.size()) : 0;
  c10d::BroadcastOptions o;
  o.rootRank = root;
  impl_->run("broadcast", 8, [&] {
    std::vector<at::Tensor> t{torch::from_blob(&size, {1}, torch::kInt64)};
    return impl_->pg->broadcast(t, o);
  });
  bytes.resize(static_cast<size_t>(size));
  if (size == 0) return;
  impl_->run("broadcast", rank() == root ? size : 0, [&] {
    std::vector<at::Tensor> t{torch::from_blob(bytes.data(), {size}, torch::kUInt8)};
    return impl_->pg->broadcast(t, o);
  });
}

void Communicator::barrier(const std::string& name) {
  Impl& m = *impl_;
  const std::string key = "mmrl/barrier/" + name;
  m.throw_if_lost();
  m.store->add(key, 1);
  m.wait_for([&] { return m.store->add(key, 0) >= m.cfg.world_size; });
}

void Communicator::put(const std::string& key, const std::string& value) {
  impl_->throw_if_lost();
  impl_->store->set("mmrl/msg/" + key, to_bytes(value));
}

std::string Communicator::wait_get(const std::string& key) {
  Impl& m = *impl_;
  const std::string k = "mmrl/msg/" + key;
  m.wait_for([&] { return m.store->check({k}); });
  return to_string(m.store->get(k));
}

void Communicator::abort(const std::string& why) noexcept {
  Impl& m = *impl_;
  if (!m.lost_message().empty() || m.cfg.world_size <= 1) return;
  try {
    m.self_aborted = true;
    m.store->set(kAbortKey, to_bytes("rank " + std::to_string(m.cfg.rank) + " stopped: " + why));
    // Give the others' watchdogs a moment to read it before this process (maybe the store) goes.
    const auto t0 = Clock::now();
    while (m.store->add(std::string(kAbortKey) + "/ack", 0) < m.cfg.world_size - 1 &&
           seconds_between(t0, Clock::now()) < std::min(3.0, m.cfg.timeout_seconds))
      std::this_thread::sleep_for(Ms(20));
  } catch (...) {
  }
}

void Communicator::finish() {
  Impl& m = *impl_;
  if (m.pg) barrier("finish");
  m.finished = true;
  m.stop = true;
  if (m.watchdog.joinable()) m.watchdog.join();
}

void Communicator::set_local_check(std::function<std::string()> check) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->local_check = std::move(check);
}

int64_t Communicator::payload_bytes() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->payload;
}
int64_t Communicator::collective_calls() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->calls;
}
double Communicator::collective_seconds() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->comm_seconds;
}

}  // namespace mmrl::ppo
