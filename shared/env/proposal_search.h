#pragma once
// The learned policy searching at run time among its own proposals: its action, then samples of a
// Gaussian around it, each played ahead in a copy of the env by the planner's look-ahead
// (choose_safe_proposal, planner.h). The action is kept while it survives 2 s; when it does not, the
// best-scoring sample is played. Every action played is one the policy proposed; the look-ahead only
// picks, so the proposals carry the skill (figures: docs/OBSTACLES.md).
#include <random>

#include "shared/env/planner.h"

namespace mmrl {

struct ProposalSearchConfig {
  int proposals = 41;      // the action itself, then proposals - 1 samples
  float std_unit = 0.45f;  // sample std in units of each dim's half range (action_unit_scale); about the
                           // shipped policy's exploration std at the end of training
  PlannerConfig look;      // the look-ahead: horizon and the continuation speeds (default {1.6})
  ProposalSearchConfig() { look.speeds = {1.6f}; }
};

void validate(const ProposalSearchConfig& c);  // throws std::invalid_argument with the reason

// Writes the action to play for `env` (12, normalized, clamped to the database) and returns which
// proposal it is (0: `action12` itself). `rng` draws the samples. Throws if no proposal is finite
// (a NaN action: the samples around it are NaN too).
int search_proposals(const ObstacleEnv& env, const ProposalSearchConfig& c, const float* action12,
                     std::mt19937_64& rng, float* out12);

}  // namespace mmrl
