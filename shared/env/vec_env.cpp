// N environments stepped together: every valid query goes into one batched search.
#include "shared/env/vec_env.h"

#include <stdexcept>

#include "shared/db/features.h"

namespace mmrl {

VecEnv::VecEnv(std::vector<std::unique_ptr<Env>> envs, const SearchIndex& index, uint64_t seed)
    : envs_(std::move(envs)), index_(&index) {
  if (envs_.empty()) throw std::invalid_argument("VecEnv: needs at least one environment");
  for (size_t i = 0; i < envs_.size(); ++i) {
    if (!envs_[i]) throw std::invalid_argument("VecEnv: environment " + std::to_string(i) + " is null");
    if (envs_[i]->observation_size() != envs_[0]->observation_size())
      throw std::invalid_argument("VecEnv: environments have different observation sizes");
    rngs_.emplace_back(seed + i);
  }
  queries_.resize(envs_.size() * feature::kDims);
  results_.resize(envs_.size());
  valid_.resize(envs_.size());
}

void VecEnv::reset(float* obs) {
  const int obs_size = observation_size();
  for (int i = 0; i < size(); ++i) {
    envs_[i]->reset(rngs_[i]);
    envs_[i]->observe(obs + static_cast<size_t>(i) * obs_size);
  }
}

void VecEnv::step(const float* actions, float* obs, StepInfo* infos) {
  const int n = size();
  // Valid queries are packed densely so one search_batch serves them all.
  int batch = 0;
  for (int i = 0; i < n; ++i) {
    valid_[i] = envs_[i]->begin_step(actions + static_cast<size_t>(i) * ActionLayout::kSize,
                                     &queries_[static_cast<size_t>(batch) * feature::kDims], infos[i]);
    if (valid_[i]) ++batch; else ++invalid_actions_;
  }
  if (batch > 0) index_->search_batch(queries_.data(), batch, results_.data());
  const int obs_size = observation_size();
  int k = 0;
  for (int i = 0; i < n; ++i) {
    envs_[i]->end_step(valid_[i] ? results_[k++] : SearchResult{}, infos[i]);
    if (infos[i].done) {
      if (infos[i].success) ++successes_;
      ++episodes_;
      envs_[i]->reset(rngs_[i]);
    }
    envs_[i]->observe(obs + static_cast<size_t>(i) * obs_size);
  }
}

}  // namespace mmrl
