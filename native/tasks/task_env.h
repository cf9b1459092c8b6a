#pragma once
// The mmrl tasks ("plane", later "obstacles") as BatchEnvs over the shared VecEnv.
#include <functional>

#include "native/tasks/batch_env.h"
#include <vector>

#include "shared/env/obstacle_env.h"
#include "shared/env/obstacle_field.h"
#include "shared/env/plane_env.h"
#include "shared/env/sensor.h"
#include "shared/search/search.h"

namespace mmrl::tasks {

using EnvMaker = std::function<std::unique_ptr<Env>()>;

// n envs made by `make`, stepped by a VecEnv (one batched search per step).
std::unique_ptr<BatchEnv> make_vec_batch(EnvMaker make, const SearchIndex& index, int n);
// The task by name ("plane" or "obstacles") with default options; throws on unknown names.
std::unique_ptr<BatchEnv> make_task_batch(const std::string& env_name, const Database& db,
                                          const SearchIndex& index, int n);

// Switches and scene of the obstacle task (ignored by "plane"). With curriculum the batch starts at
// level 0 and BatchEnv::end_iteration promotes it; without, it stays at level 10. set_level overrides.
struct TaskOptions {
  bool hit_reward = true;
  bool curriculum = true;
  ObstacleFieldConfig field;  // the discs: count, arena, sizes, speed
  std::vector<float> sensor_lookahead = SensorConfig{}.lookahead;  // seconds of the predicted planes
  MotionTerms terms;  // reward terms beyond the paper's, both tasks (0 = off)
};
// The obstacle env's config for these options (reward, scene, sensor; the level is the env's default, 10).
ObstacleEnvConfig obstacle_env_config(const TaskOptions& options);
std::unique_ptr<BatchEnv> make_task_batch(const std::string& env_name, const Database& db,
                                          const SearchIndex& index, int n, const TaskOptions& options);
// The batch of fixed evaluation episodes: options' reward and scene, no curriculum, at the hardest level.
std::unique_ptr<BatchEnv> make_eval_batch(const std::string& env_name, const Database& db, const SearchIndex& index,
                                          int n, TaskOptions options);

}  // namespace mmrl::tasks
