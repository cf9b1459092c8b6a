// Run-time search among a policy's proposals (see proposal_search.h).
#include "shared/env/proposal_search.h"

#include "shared/anim/rng.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/env/action_codec.h"

namespace mmrl {

void validate(const ProposalSearchConfig& c) {
  if (c.proposals < 1 || c.proposals > 1000)
    throw std::invalid_argument("ProposalSearchConfig: proposals must be in 1..1000");
  if (!(c.std_unit >= 0.0f) || !std::isfinite(c.std_unit))
    throw std::invalid_argument("ProposalSearchConfig: std_unit must be finite and >= 0");
  validate(c.look);
  if (c.look.speeds.empty()) throw std::invalid_argument("ProposalSearchConfig: the look-ahead needs speeds");
}

int search_proposals(const ObstacleEnv& env, const ProposalSearchConfig& c, const float* action12,
                     std::mt19937_64& rng, float* out12) {
  validate(c);
  constexpr int A = ActionLayout::kSize;
  float scale[A];
  action_unit_scale(env.matcher().database(), scale);
  std::vector<float> list(static_cast<size_t>(c.proposals) * A);
  rng::Normal normal;  // portable: the page's search samples what the native evaluation samples
  for (int k = 0; k < c.proposals; ++k)
    for (int j = 0; j < A; ++j) list[k * A + j] = action12[j] + (k ? c.std_unit * scale[j] * normal(rng) : 0.0f);
  const int chosen = choose_safe_proposal(env, c.look, list.data(), c.proposals, out12);
  if (chosen < 0) throw std::invalid_argument("search_proposals: the action is not finite (NaN or inf)");
  return chosen;
}

}  // namespace mmrl
