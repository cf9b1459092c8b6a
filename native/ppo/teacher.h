#pragma once
// A teacher labels states with the action it would take; the trainer adds a behaviour-cloning
// term that pulls the policy's mean towards those labels and fades out over `bc_steps`, after
// which training is plain PPO. The states are the ones the policy itself visits (as in DAgger),
// and the labels are fresh every iteration, so resume stays exact.
#include <functional>
#include <string>

#include "native/tasks/batch_env.h"
#include "shared/env/planner.h"
#include "shared/env/proposal_search.h"

namespace mmrl::ppo {

using tasks::BatchEnv;

// Writes count actions (count x 12, normalized env actions) for envs[0..count) of `batch`, now.
// `students` (count x 12): the student's own actions there (the search teacher samples around them).
using Teacher = std::function<void(BatchEnv& batch, const int* envs, int count, float* actions, const float* students)>;

// The look-ahead planner with `config`, spread over `threads` threads; obstacle envs only.
Teacher planner_teacher(PlannerConfig config, int threads);

// The policy searching at run time (shared/env/proposal_search.h) as the teacher of the policy
// itself: the label is what the search plays around the student's action (its action where that
// is safe for 2 s, else the best of the samples around it), so the student learns to do what its
// search would. The samples are seeded from the student's actions.
Teacher search_teacher(ProposalSearchConfig config, int threads);

// "planner": the look-ahead planner (shared/env/planner.h) in its cheaper teacher setting
// (10 headings, one speed, 10 steps, PlannerConfig::momentum = `momentum`), spread over `threads`
// threads; "search": search_teacher with the default ProposalSearchConfig (momentum unused).
// Throws on unknown names.
Teacher make_teacher(const std::string& name, int threads, float momentum = 0.0f);

}  // namespace mmrl::ppo
