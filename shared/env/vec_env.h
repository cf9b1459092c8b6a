#pragma once
#include <memory>

#include "shared/env/env.h"

namespace mmrl {

// N environments stepped together with one batched search. Deterministic: env i is
// seeded with seed + i (one mt19937_64 per env, reused by its auto-resets). Finished
// environments reset automatically: the obs returned is the new episode's, the info the
// finished one's. Rejected (NaN/inf) actions are left out of the batch and counted.
class VecEnv {
 public:
  VecEnv(std::vector<std::unique_ptr<Env>> envs, const SearchIndex& index, uint64_t seed);
  int size() const { return static_cast<int>(envs_.size()); }
  int observation_size() const { return envs_[0]->observation_size(); }
  void reset(float* obs);                                   // n * obs_size
  void step(const float* actions, float* obs, StepInfo* infos);  // n * 12 in, n * obs_size out
  Env& env(int i) { return *envs_[i]; }
  int invalid_actions() const { return invalid_actions_; }
  int episodes() const { return episodes_; }    // finished since construction
  int successes() const { return successes_; }  // of those, successful

 private:
  std::vector<std::unique_ptr<Env>> envs_;
  const SearchIndex* index_;
  std::vector<std::mt19937_64> rngs_;
  std::vector<float> queries_;
  std::vector<SearchResult> results_;
  std::vector<uint8_t> valid_;
  int invalid_actions_ = 0;
  int episodes_ = 0, successes_ = 0;
};

}  // namespace mmrl
