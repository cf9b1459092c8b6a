#include "native/ppo/teacher.h"

#include <stdexcept>

#include "native/tasks/batch_planning.h"

namespace mmrl::ppo {
namespace {

// The planner in its cheaper teacher setting.
PlannerConfig teacher_planner(float momentum) {
  PlannerConfig c;
  c.momentum = momentum;
  c.heading_offsets_deg = {0, 30, -30, 60, -60, 90, -90, 135, -135, 180};
  c.speeds = {1.6f};
  return c;
}

}  // namespace

Teacher search_teacher(ProposalSearchConfig config, int threads) {
  validate(config);
  return [config, threads](BatchEnv& batch, const int* envs, int count, float* actions, const float* students) {
    if (!students) throw std::invalid_argument("the search teacher needs the student's actions");
    tasks::search_actions(batch, envs, count, config, threads, students, actions);
  };
}

Teacher planner_teacher(PlannerConfig config, int threads) {
  validate(config);
  return [config, threads](BatchEnv& batch, const int* envs, int count, float* actions, const float*) {
    tasks::plan_actions(batch, envs, count, config, threads, actions);
  };
}

Teacher make_teacher(const std::string& name, int threads, float momentum) {
  if (name == "planner") return planner_teacher(teacher_planner(momentum), threads);
  if (name == "search") return search_teacher(ProposalSearchConfig{}, threads);
  throw std::runtime_error("unknown teacher '" + name + "' (known: planner, search)");
}

}  // namespace mmrl::ppo
