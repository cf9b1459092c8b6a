#include "native/eval/full_pose_env.h"

#include <stdexcept>

#include "shared/env/obstacle_env.h"

namespace mmrl::eval {

tasks::EnvMaker full_pose_env_maker(const std::string& env_name, const Database& db, const SearchIndex& index,
                                  const PlaneEnvConfig& plane, const ObstacleEnvConfig& obstacles) {
  const Database* d = &db;
  const SearchIndex* ix = &index;
  if (env_name == "plane") {
    PlaneEnvConfig c = plane;
    c.matcher.full_pose = true;
    return [d, ix, c] { return std::unique_ptr<Env>(new PlaneEnv(*d, *ix, c)); };
  }
  if (env_name == "obstacles") {
    ObstacleEnvConfig c = obstacles;
    c.matcher.full_pose = true;
    return [d, ix, c] { return std::unique_ptr<Env>(new ObstacleEnv(*d, *ix, c)); };
  }
  throw std::runtime_error("unknown env '" + env_name + "' (known: plane, obstacles)");
}

}  // namespace mmrl::eval
