#pragma once
// A teacher labels states with the action it would take; the trainer adds a behaviour-cloning
// term that pulls the policy's mean towards those labels and fades out over `bc_steps`, after
// which training is plain PPO. The states are the ones the policy itself visits (as in DAgger),
// and the labels are fresh every iteration, or (teacher_buffer) aggregated in a ring the checkpoint
// holds, so resume stays exact.
#include <functional>
#include <string>

#include "native/ppo/batch_env.h"
#include "shared/env/planner.h"
#include "shared/env/proposal_search.h"

namespace mmrl::ppo {

// Writes count actions (count x 12, normalized env actions) for envs[0..count) of `batch`, now.
// `hints` (count x 12, may be null): the student's actions there (PlannerConfig::hint_tolerance).
using Teacher = std::function<void(BatchEnv& batch, const int* envs, int count, float* actions, const float* hints)>;

// The look-ahead planner with `config`, spread over `threads` threads; obstacle envs only.
Teacher planner_teacher(PlannerConfig config, int threads);

// The policy searching at run time (shared/env/proposal_search.h) as the teacher of the policy
// itself: the label is what the search plays around the student's action (its action where that
// is safe for 2 s, else the best of the samples around it), so the student learns to do what its
// search would. Needs the hints (the student's actions); the samples are seeded from them.
Teacher search_teacher(ProposalSearchConfig config, int threads);

// "planner": the look-ahead planner (shared/env/planner.h) in its cheaper teacher setting
// (10 headings, one speed, 10 steps, PlannerConfig::momentum = `momentum`, hint_tolerance =
// `agree`, hint_heading = `agree_heading`), spread over `threads` threads; "search": search_teacher
// with the default ProposalSearchConfig (momentum and agree unused). Throws on unknown names.
Teacher make_teacher(const std::string& name, int threads, float momentum = 0.0f, float agree = 0.0f,
                     bool agree_heading = false);

// The teacher's whole ranking (config teacher_ranking): for each labelled env, every candidate the
// planner plays (size of them, planner_candidates' order: actions count x size x 12, scores count x size).
using RankingTeacher = std::function<void(BatchEnv& batch, const int* envs, int count, float* actions, float* scores)>;
struct Ranking {
  RankingTeacher label;
  int size = 0;
};
Ranking make_ranking_teacher(const std::string& name, int threads, float momentum = 0.0f);

}  // namespace mmrl::ppo
