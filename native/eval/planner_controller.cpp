#include "native/eval/planner_controller.h"

#include <numeric>
#include <vector>

#include "native/tasks/batch_planning.h"

namespace mmrl::eval {

// The planner, asked for every env of the batch (one thread, as evaluation timings assume).
Controller planner_controller(PlannerConfig config) {
  validate(config);
  return [config](BatchEnv& batch, const float*, int n, float* actions) {
    std::vector<int> envs(n);
    std::iota(envs.begin(), envs.end(), 0);
    tasks::plan_actions(batch, envs.data(), n, config, 1, actions);
  };
}

}  // namespace mmrl::eval
