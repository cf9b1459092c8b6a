#include "native/ppo/teacher.h"

#include <algorithm>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mmrl::ppo {

Teacher planner_teacher(PlannerConfig config, int threads) {
  validate(config);
  return [config, threads](BatchEnv& batch, const int* envs, int count, float* actions, const float* hints) {
    std::vector<const ObstacleEnv*> targets(count);
    for (int k = 0; k < count; ++k) {
      targets[k] = dynamic_cast<const ObstacleEnv*>(batch.env(envs[k]));
      if (!targets[k]) throw std::runtime_error("the planner needs obstacle envs (--env obstacles)");
    }
    // Each label plays its own copies of one env: independent, so the split cannot change a label.
    auto work = [&](int begin, int end) {
      for (int k = begin; k < end; ++k) planner_action(*targets[k], config, actions + k * BatchEnv::action_size(),
                                                 hints ? hints + k * BatchEnv::action_size() : nullptr);
    };
    const int t = std::max(1, std::min(threads, count));
    std::vector<std::thread> pool;
    for (int w = 1; w < t; ++w) pool.emplace_back(work, count * w / t, count * (w + 1) / t);
    work(0, count / t);
    for (std::thread& th : pool) th.join();
  };
}

Teacher make_teacher(const std::string& name, int threads, float momentum, float agree, bool agree_heading) {
  if (name == "planner") {
    PlannerConfig c;
    c.momentum = momentum;
    c.hint_tolerance = agree;
    c.hint_heading = agree_heading;
    c.heading_offsets_deg = {0, 30, -30, 60, -60, 90, -90, 135, -135, 180};
    c.speeds = {1.6f};
    return planner_teacher(c, threads);
  }
  throw std::runtime_error("unknown teacher '" + name + "' (known: planner)");
}

}  // namespace mmrl::ppo
