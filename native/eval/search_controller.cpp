#include "native/eval/search_controller.h"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace mmrl::eval {

long SearchLog::replaced_in(const EvalResult& r) const {
  long count = 0;
  for (size_t i = 0; i < chosen.size() && i < r.lengths.size(); ++i) {
    const auto& calls = chosen[i];
    const size_t counted = std::min<size_t>(calls.size(), r.lengths[i]);
    count += std::count_if(calls.begin(), calls.begin() + counted, [](int k) { return k > 0; });
  }
  return count;
}

Controller with_proposal_search(Controller inner, ProposalSearchConfig config, uint64_t seed,
                                std::shared_ptr<SearchLog> log) {
  validate(config);
  if (!log) throw std::invalid_argument("with_proposal_search: needs a log");
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [inner = std::move(inner), config, rng, log](BatchEnv& batch, const float* obs, int n, float* actions) {
    inner(batch, obs, n, actions);
    const int A = BatchEnv::action_size();
    if (static_cast<int>(log->chosen.size()) < n) log->chosen.resize(n);
    float played[ActionLayout::kSize];
    for (int i = 0; i < n; ++i) {
      const auto* env = dynamic_cast<const ObstacleEnv*>(batch.env(i));
      if (!env) throw std::runtime_error("the proposal search needs obstacle envs (--env obstacles)");
      log->chosen[i].push_back(search_proposals(*env, config, actions + i * A, *rng, played));
      std::copy(played, played + A, actions + i * A);
    }
  };
}

}  // namespace mmrl::eval
