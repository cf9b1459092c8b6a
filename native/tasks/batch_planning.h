#pragma once
// The look-ahead planner and the run-time search (shared/env/planner.h, proposal_search.h) asked
// for several obstacle envs of a batch at once, spread over threads. Each env's answer is worked
// out on its own copies of that env, so the split cannot change an answer. Throws for envs that
// are not obstacle envs. The teacher (native/ppo) and evaluation (native/eval) both use them.
#include "native/tasks/batch_env.h"
#include "shared/env/planner.h"
#include "shared/env/proposal_search.h"

namespace mmrl::tasks {

// actions: count x 12, the planner's action for env envs[k].
void plan_actions(BatchEnv& batch, const int* envs, int count, const PlannerConfig& config, int threads,
                  float* actions);
// actions: count x 12, what the search plays around `proposers` (count x 12); each env's samples
// are seeded from its proposer's action, so the same state and proposer give the same answer.
void search_actions(BatchEnv& batch, const int* envs, int count, const ProposalSearchConfig& config, int threads,
                    const float* proposers, float* actions);

}  // namespace mmrl::tasks
