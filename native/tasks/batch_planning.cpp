#include "native/tasks/batch_planning.h"

#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mmrl::tasks {
namespace {

// Calls work(k, env k) for envs[0..count) of `batch`, spread over `threads` threads.
template <class F>
void for_each_obstacle_env(BatchEnv& batch, const int* envs, int count, int threads, F work) {
  std::vector<const ObstacleEnv*> targets(count);
  for (int k = 0; k < count; ++k) {
    targets[k] = dynamic_cast<const ObstacleEnv*>(batch.env(envs[k]));
    if (!targets[k]) throw std::runtime_error("the planner and the search need obstacle envs (--env obstacles)");
  }
  auto range = [&](int begin, int end) {
    for (int k = begin; k < end; ++k) work(k, *targets[k]);
  };
  const int t = std::max(1, std::min(threads, count));
  std::vector<std::thread> pool;
  for (int w = 1; w < t; ++w) pool.emplace_back(range, count * w / t, count * (w + 1) / t);
  range(0, count / t);
  for (std::thread& th : pool) th.join();
}

uint64_t seed_of(const float* action12) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes
  unsigned char bytes[sizeof(float) * ActionLayout::kSize];
  std::memcpy(bytes, action12, sizeof(bytes));
  for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

}  // namespace

void plan_actions(BatchEnv& batch, const int* envs, int count, const PlannerConfig& config, int threads,
                  float* actions) {
  validate(config);
  const int A = BatchEnv::action_size();
  for_each_obstacle_env(batch, envs, count, threads,
                        [&](int k, const ObstacleEnv& env) { planner_action(env, config, actions + k * A); });
}

void search_actions(BatchEnv& batch, const int* envs, int count, const ProposalSearchConfig& config, int threads,
                    const float* proposers, float* actions) {
  validate(config);
  if (!proposers) throw std::invalid_argument("the search needs the proposer's actions");
  const int A = BatchEnv::action_size();
  for_each_obstacle_env(batch, envs, count, threads, [&](int k, const ObstacleEnv& env) {
    const float* proposer = proposers + k * A;
    std::mt19937_64 rng(seed_of(proposer));
    search_proposals(env, config, proposer, rng, actions + k * A);  // throws on a NaN proposer
  });
}

}  // namespace mmrl::tasks
