#include "native/eval/baseline_controller.h"

#include <stdexcept>

#include "shared/env/env.h"

namespace mmrl::eval {

// Any task with a target (plane, obstacles): the baseline ignores everything but the goal.
Controller baseline_controller(BaselineConfig config) {
  return [config](BatchEnv& batch, const float*, int n, float* actions) {
    for (int i = 0; i < n; ++i) {
      Env* env = batch.env(i);
      Vec3 goal;
      if (!env || !env->target(goal)) throw std::runtime_error("the baseline controller needs envs with a target");
      baseline_action(env->matcher(), goal, config, actions + i * BatchEnv::action_size());
    }
  };
}

}  // namespace mmrl::eval
