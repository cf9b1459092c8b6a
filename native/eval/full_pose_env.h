#pragma once
// The task envs as the page plays them: full pose on (the pose is what quality is measured on).
// Root motion and searches are those of the fast path, so the episodes are the same.
#include "native/tasks/task_env.h"
#include "shared/env/obstacle_env.h"
#include "shared/env/plane_env.h"

namespace mmrl::eval {

// "plane" (with `plane` as its config) or "obstacles" (with `obstacles`: level 10 by default); throws on
// other names.
tasks::EnvMaker full_pose_env_maker(const std::string& env_name, const Database& db, const SearchIndex& index,
                                  const PlaneEnvConfig& plane = {}, const ObstacleEnvConfig& obstacles = {});

}  // namespace mmrl::eval
