#include "native/ppo/planner_controller.h"

#include <stdexcept>

namespace mmrl::ppo {

Controller planner_controller(PlannerConfig config) {
  validate(config);
  return [config](BatchEnv& batch, const float*, int n, float* actions) {
    for (int i = 0; i < n; ++i) {
      const auto* env = dynamic_cast<const ObstacleEnv*>(batch.env(i));
      if (!env) throw std::runtime_error("the planner controller needs obstacle envs (--env obstacles)");
      planner_action(*env, config, actions + i * BatchEnv::action_size());
    }
  };
}

}  // namespace mmrl::ppo
