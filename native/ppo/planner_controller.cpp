#include "native/ppo/planner_controller.h"

#include <numeric>
#include <vector>

#include "native/ppo/teacher.h"

namespace mmrl::ppo {

// The teacher's planner, asked for every env of the batch (one thread, as evaluation timings assume).
Controller planner_controller(PlannerConfig config) {
  const Teacher plan = planner_teacher(std::move(config), 1);
  return [plan](BatchEnv& batch, const float*, int n, float* actions) {
    std::vector<int> envs(n);
    std::iota(envs.begin(), envs.end(), 0);
    plan(batch, envs.data(), n, actions, nullptr);
  };
}

}  // namespace mmrl::ppo
