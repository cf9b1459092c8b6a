#include "native/ppo/baseline_controller.h"

#include <stdexcept>

#include "shared/env/plane_env.h"

namespace mmrl::ppo {

Controller baseline_controller(BaselineConfig config) {
  return [config](BatchEnv& batch, const float*, int n, float* actions) {
    for (int i = 0; i < n; ++i) {
      auto* plane = dynamic_cast<PlaneEnv*>(batch.env(i));
      if (!plane) throw std::runtime_error("the baseline controller needs the plane task's envs");
      baseline_action(plane->matcher(), plane->goal(), config, actions + i * BatchEnv::action_size());
    }
  };
}

}  // namespace mmrl::ppo
