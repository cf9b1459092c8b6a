#include <catch2/catch.hpp>

#include <numeric>
#include <vector>

#include "native/eval/baseline_controller.h"
#include "native/eval/search_controller.h"
#include "native/tasks/task_env.h"
#include "shared/db/database_sources.h"
#include "shared/env/curriculum.h"

using namespace mmrl;

namespace {

struct Run {
  eval::EvalResult result;
  long sampled = 0;
};

Run run(const Database& db, const SearchIndex& index, int proposals, uint64_t seed) {
  auto batch = tasks::make_task_batch("obstacles", db, index, 12, {true, false});
  batch->set_level(kCurriculumMaxLevel);
  ProposalSearchConfig c;
  c.proposals = proposals;
  auto log = std::make_shared<eval::SearchLog>();
  const eval::Controller searched = eval::with_proposal_search(eval::baseline_controller(), c, seed, log);
  Run r;
  r.result = eval::evaluate(*batch, searched, 1000003, batch->step_seconds());
  r.sampled = log->replaced_in(r.result);
  return r;
}

}  // namespace

TEST_CASE("proposal search controller: fewer collisions than its proposer, seeded, counted", "[ppo][eval][search]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  auto plain_batch = tasks::make_task_batch("obstacles", db, index, 12, {true, false});
  plain_batch->set_level(kCurriculumMaxLevel);
  const eval::EvalResult plain = eval::evaluate(*plain_batch, eval::baseline_controller(), 1000003, 0.2f);
  const Run a = run(db, index, 21, 5), b = run(db, index, 21, 5);
  INFO("collisions: baseline " << plain.collisions << ", searched " << a.result.collisions << "; samples played "
                               << a.sampled);
  CHECK(a.result.collisions < plain.collisions);
  CHECK(a.result.lengths == b.result.lengths);  // the same seed plays the same samples
  CHECK(a.sampled == b.sampled);
  const long steps = std::accumulate(a.result.lengths.begin(), a.result.lengths.end(), 0L);
  CHECK(a.sampled > 0);
  CHECK(a.sampled < steps);
  // One proposal: the proposer itself, never a sample.
  const Run one = run(db, index, 1, 5);
  CHECK(one.sampled == 0);
  CHECK(one.result.lengths == plain.lengths);
  ProposalSearchConfig bad;
  bad.proposals = 0;
  CHECK_THROWS_AS(eval::with_proposal_search(eval::baseline_controller(), bad, 1, std::make_shared<eval::SearchLog>()),
                  std::invalid_argument);
}
