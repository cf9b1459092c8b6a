#include "native/ppo/teacher.h"

#include <algorithm>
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
    if (!targets[k]) throw std::runtime_error("the planner needs obstacle envs (--env obstacles)");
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

}  // namespace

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
  throw std::runtime_error("unknown teacher '" + name + "' (known: planner)");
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
