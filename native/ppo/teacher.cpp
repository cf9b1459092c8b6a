#include "native/ppo/teacher.h"

#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mmrl::ppo {
namespace {

// Calls work(k, env k) for envs[0..count) of `batch`, spread over `threads` threads. Each call plays
// its own copies of one env: independent, so the split cannot change a label.
template <class F>
void for_each_obstacle_env(BatchEnv& batch, const int* envs, int count, int threads, F work) {
  std::vector<const ObstacleEnv*> targets(count);
  for (int k = 0; k < count; ++k) {
    targets[k] = dynamic_cast<const ObstacleEnv*>(batch.env(envs[k]));
    if (!targets[k]) throw std::runtime_error("the teacher needs obstacle envs (--env obstacles)");
  }
  auto range = [&](int begin, int end) {
    for (int k = begin; k < end; ++k) work(k, *targets[k]);
  };
  const int t = std::max(1, std::min(threads, count));
  std::vector<std::thread> pool;
  for (int w = 1; w < t; ++w) pool.emplace_back(range, count * w / t, count * (w + 1) / t);
  range(0, count / t);
  for (std::thread& th : pool) th.join();
}

// The planner in its cheaper teacher setting.
PlannerConfig teacher_planner(float momentum) {
  PlannerConfig c;
  c.momentum = momentum;
  c.heading_offsets_deg = {0, 30, -30, 60, -60, 90, -90, 135, -135, 180};
  c.speeds = {1.6f};
  return c;
}

// Seeds a label's samples from the student's action there: the same state and student give the
// same label, so a resumed run labels as the uninterrupted one does.
uint64_t seed_of(const float* action12) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes
  unsigned char bytes[sizeof(float) * ActionLayout::kSize];
  std::memcpy(bytes, action12, sizeof(bytes));
  for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

}  // namespace

Teacher search_teacher(ProposalSearchConfig config, int threads) {
  validate(config);
  return [config, threads](BatchEnv& batch, const int* envs, int count, float* actions, const float* hints) {
    if (!hints) throw std::invalid_argument("the search teacher needs the student's actions");
    const int A = BatchEnv::action_size();
    for_each_obstacle_env(batch, envs, count, threads, [&](int k, const ObstacleEnv& env) {
      const float* student = hints + k * A;
      std::mt19937_64 rng(seed_of(student));
      search_proposals(env, config, student, rng, actions + k * A);  // throws on a NaN student
    });
  };
}

Teacher planner_teacher(PlannerConfig config, int threads) {
  validate(config);
  return [config, threads](BatchEnv& batch, const int* envs, int count, float* actions, const float* hints) {
    const int A = BatchEnv::action_size();
    for_each_obstacle_env(batch, envs, count, threads, [&](int k, const ObstacleEnv& env) {
      planner_action(env, config, actions + k * A, hints ? hints + k * A : nullptr);
    });
  };
}

Teacher make_teacher(const std::string& name, int threads, float momentum, float agree, bool agree_heading) {
  if (name == "planner") {
    PlannerConfig c = teacher_planner(momentum);
    c.hint_tolerance = agree;
    c.hint_heading = agree_heading;
    return planner_teacher(c, threads);
  }
  if (name == "search") return search_teacher(ProposalSearchConfig{}, threads);
  throw std::runtime_error("unknown teacher '" + name + "' (known: planner, search)");
}

Ranking make_ranking_teacher(const std::string& name, int threads, float momentum) {
  if (name != "planner") throw std::runtime_error("unknown teacher '" + name + "' (known: planner)");
  const PlannerConfig config = teacher_planner(momentum);
  validate(config);
  Ranking r;
  r.size = planner_candidate_count(config);
  r.label = [config, threads, size = r.size](BatchEnv& batch, const int* envs, int count, float* actions, float* scores) {
    const int A = BatchEnv::action_size();
    for_each_obstacle_env(batch, envs, count, threads, [&](int k, const ObstacleEnv& env) {
      planner_candidates(env, config, actions + static_cast<size_t>(k) * size * A, scores + static_cast<size_t>(k) * size);
    });
  };
  return r;
}

}  // namespace mmrl::ppo
