#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "native/tasks/task_env.h"
#include "native/ppo/teacher.h"
#include "native/ppo/trainer.h"
#include "shared/db/database_sources.h"
#include "shared/env/baseline.h"
#include "shared/env/curriculum.h"
#include "shared/env/plane_env.h"

using namespace mmrl;

namespace {

ppo::PpoConfig teacher_config() {
  ppo::PpoConfig c;
  c.env = "obstacles";
  c.num_envs = 8;
  c.rollout_steps = 16;
  c.total_steps = 8 * 16 * 6;
  c.threads = 1;
  c.seed = 4;
  c.teacher = "planner";
  c.teacher_labels = 64;
  c.bc_coef = 50.0f;  // cloning dominates the PPO terms, so the test sees it alone
  c.bc_steps = c.total_steps;
  return c;
}

// Mean squared distance (unit-free, normalized action space) between the trainer's mean action
// and the teacher's on the first observations of a fixed batch of episodes.
double distance_to_teacher(ppo::Trainer& trainer, tasks::BatchEnv& batch, const ppo::Teacher& teacher) {
  const int n = batch.size(), A = tasks::BatchEnv::action_size();
  std::vector<float> obs(static_cast<size_t>(n) * batch.observation_size()), mine(n * A), theirs(n * A);
  batch.reset(99, obs.data());
  std::vector<int> envs(n);
  for (int i = 0; i < n; ++i) envs[i] = i;
  teacher(batch, envs.data(), n, theirs.data(), nullptr);
  trainer.act_mean(obs.data(), n, mine.data());
  double d = 0;
  for (int k = 0; k < n * A; ++k) d += (mine[k] - theirs[k]) * (mine[k] - theirs[k]);
  return d / n;
}

}  // namespace

TEST_CASE("the planner teacher labels obstacle envs and refuses others", "[ppo][teacher]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  auto obstacles = tasks::make_task_batch("obstacles", db, index, 4, {true, false});
  std::vector<float> obs(4 * obstacles->observation_size()), a1(4 * 12), a2(4 * 12);
  obstacles->reset(1, obs.data());
  const int envs[4] = {0, 1, 2, 3};
  ppo::make_teacher("planner", 1)(*obstacles, envs, 4, a1.data(), nullptr);
  ppo::make_teacher("planner", 2)(*obstacles, envs, 4, a2.data(), nullptr);
  CHECK(a1 == a2);  // threads split the work, not the answers
  for (float v : a1) CHECK(std::isfinite(v));

  auto plane = tasks::make_task_batch("plane", db, index, 2);
  std::vector<float> pobs(2 * plane->observation_size());
  plane->reset(1, pobs.data());
  CHECK_THROWS_WITH(ppo::make_teacher("planner", 1)(*plane, envs, 2, a1.data(), nullptr), Catch::Contains("obstacle envs"));
  CHECK_THROWS_WITH(ppo::make_teacher("oracle", 1), Catch::Contains("unknown teacher"));
}

TEST_CASE("the search teacher labels with what the run-time search plays around the student", "[ppo][teacher]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  const int n = 6, A = 12;
  auto batch = tasks::make_task_batch("obstacles", db, index, n, {true, false});
  batch->set_level(kCurriculumMaxLevel);
  std::vector<float> obs(n * batch->observation_size()), hints(n * A), a1(n * A), a2(n * A);
  batch->reset(3, obs.data());
  std::vector<int> envs(n);
  for (int i = 0; i < n; ++i) {
    envs[i] = i;
    baseline_action(batch->env(i)->matcher(), dynamic_cast<const ObstacleEnv*>(batch->env(i))->goal(), {}, &hints[i * A]);
  }
  ppo::make_teacher("search", 1)(*batch, envs.data(), n, a1.data(), hints.data());
  ppo::make_teacher("search", 2)(*batch, envs.data(), n, a2.data(), hints.data());
  CHECK(a1 == a2);  // seeded from the student's action, not from the thread or the call
  for (int i = 0; i < n; ++i) {
    const auto& env = *dynamic_cast<const ObstacleEnv*>(batch->env(i));
    float own[12];
    REQUIRE(sanitize_action(db, &hints[i * A], own));
    if (std::equal(own, own + A, &a1[i * A])) continue;  // the student's own action: kept
    // A sample instead: the student's action fails the look-ahead and the sample beats it.
    std::vector<float> pair(own, own + A);
    pair.insert(pair.end(), &a1[i * A], &a1[i * A] + A);
    float chosen[12];
    PlannerConfig look;
    look.speeds = {1.6f};
    CHECK(choose_safe_proposal(env, look, pair.data(), 2, chosen) == 1);
  }
  CHECK_THROWS_WITH(ppo::make_teacher("search", 1)(*batch, envs.data(), n, a1.data(), nullptr),
                    Catch::Contains("student's actions"));
  std::fill(hints.begin(), hints.end(), std::nanf(""));
  CHECK_THROWS_WITH(ppo::make_teacher("search", 1)(*batch, envs.data(), n, a1.data(), hints.data()),
                    Catch::Contains("not finite"));
}

TEST_CASE("the teacher term pulls the policy towards the teacher, then fades out", "[ppo][teacher][train]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  ppo::PpoConfig c = teacher_config();
  ppo::Trainer trainer(c, tasks::make_task_batch("obstacles", db, index, c.num_envs, {true, true}));
  auto probe = tasks::make_task_batch("obstacles", db, index, 32, {true, false});
  const ppo::Teacher teacher = ppo::make_teacher("planner", 1);
  const double before = distance_to_teacher(trainer, *probe, teacher);
  std::vector<ppo::IterationStats> stats;
  while (!trainer.finished()) stats.push_back(trainer.iterate());
  const double after = distance_to_teacher(trainer, *probe, teacher);
  // The same run without the teacher term, for comparison.
  ppo::PpoConfig plain_config = c;
  plain_config.teacher = "";
  ppo::Trainer plain(plain_config, tasks::make_task_batch("obstacles", db, index, c.num_envs, {true, true}));
  while (!plain.finished()) plain.iterate();
  const double without = distance_to_teacher(plain, *probe, teacher);
  INFO("distance to the teacher before " << before << ", after " << after << ", PPO alone " << without);
  CHECK(after < 0.85 * before);
  CHECK(after < 0.85 * without);
  REQUIRE(stats.size() == 6);
  CHECK(stats.front().bc_weight == Approx(50.0));
  for (size_t k = 1; k < stats.size(); ++k) CHECK(stats[k].bc_weight < stats[k - 1].bc_weight);
  CHECK(stats.front().bc_loss > 0.0);
  CHECK(stats.back().teacher_seconds > 0.0);
}

TEST_CASE("without a teacher the term is off", "[ppo][teacher]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  ppo::PpoConfig c = teacher_config();
  c.teacher = "";
  c.total_steps = 8 * 16;
  ppo::Trainer trainer(c, tasks::make_task_batch("obstacles", db, index, c.num_envs, {true, true}));
  const ppo::IterationStats s = trainer.iterate();
  CHECK(s.bc_weight == 0.0);
  CHECK(s.bc_loss == 0.0);
  CHECK(s.teacher_seconds == 0.0);
}

TEST_CASE("a run with the teacher resumes exactly", "[ppo][teacher][checkpoint]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  ppo::PpoConfig c = teacher_config();
  c.bc_coef = 1.0f;
  c.teacher_momentum = 0.5f;
  c.total_steps = 8 * 16 * 4;
  const std::string path = "ppo_teacher_resume_test_checkpoint.pt";
  auto batch = [&] { return tasks::make_task_batch("obstacles", db, index, c.num_envs, {true, true}); };

  ppo::Trainer straight(c, batch());
  while (!straight.finished()) straight.iterate();
  {
    ppo::Trainer first(c, batch());
    first.iterate();
    first.iterate();
    first.save_checkpoint(path);
  }
  ppo::Trainer resumed(c, batch());
  resumed.load_checkpoint(path);
  while (!resumed.finished()) resumed.iterate();
  CHECK(resumed.flat_parameters() == straight.flat_parameters());
  std::remove(path.c_str());
}
