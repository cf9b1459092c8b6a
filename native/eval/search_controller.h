#pragma once
// A controller (a learned policy) that searches at run time among its own proposals
// (shared/env/proposal_search.h). Obstacle envs only.
#include <cstdint>
#include <memory>
#include <vector>

#include "native/eval/evaluate.h"
#include "shared/env/proposal_search.h"

namespace mmrl::eval {

// Which proposal each call played: chosen[env][call] (0: the policy's action itself).
struct SearchLog {
  std::vector<std::vector<int>> chosen;
  // How many of the steps that counted in `r` (each env's first r.lengths[i]) played a sample.
  long replaced_in(const EvalResult& r) const;
};

// `seed` seeds the samples: the same seed and calls give the same actions.
Controller with_proposal_search(Controller inner, ProposalSearchConfig config, uint64_t seed,
                                std::shared_ptr<SearchLog> log);

}  // namespace mmrl::eval
