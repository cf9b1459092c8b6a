#pragma once
#include <memory>

#include "shared/env/env.h"

namespace mmrl {

// N environments stepped together with one batched search. Deterministic: env i is
// seeded with seed + i. Finished environments reset automatically (obs is the new episode's).
class VecEnv {
 public:
  VecEnv(std::vector<std::unique_ptr<Env>> envs, const SearchIndex& index, uint64_t seed);
  int size() const { return static_cast<int>(envs_.size()); }
  int observation_size() const { return envs_[0]->observation_size(); }
  void reset(float* obs);                                   // n * obs_size
  void step(const float* actions, float* obs, StepInfo* infos);  // n * 12 in, n * obs_size out
  Env& env(int i) { return *envs_[i]; }
  int invalid_actions() const { return invalid_actions_; }

 private:
  std::vector<std::unique_ptr<Env>> envs_;
  const SearchIndex* index_;
  std::vector<std::mt19937_64> rngs_;
  std::vector<float> queries_;
  std::vector<SearchResult> results_;
  int invalid_actions_ = 0;
};

}  // namespace mmrl
