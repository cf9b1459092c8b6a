#include "native/eval/presented_controller.h"

#include <stdexcept>
#include <vector>

#include "shared/env/click_target.h"

namespace mmrl::eval {

Controller with_goal_presentation(Controller inner, float distance) {
  if (!(distance > 0.0f)) return inner;
  return [inner = std::move(inner), distance](BatchEnv& batch, const float* obs, int n, float* actions) {
    Env* env = batch.size() > 0 ? batch.env(0) : nullptr;
    if (!env) throw std::runtime_error("goal presentation: the batch does not expose its envs");
    const ObservationLayout& layout = env->observation_layout();
    const int d = layout.size();
    std::vector<float> seen(obs, obs + static_cast<size_t>(n) * d);
    for (int i = 0; i < n; ++i) present_goal(layout, distance, &seen[static_cast<size_t>(i) * d]);
    inner(batch, seen.data(), n, actions);
  };
}

}  // namespace mmrl::eval
