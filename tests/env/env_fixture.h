#pragma once
// One small default database (3 minutes, synthesized) and its index, shared by the env tests.
#include "shared/db/database_sources.h"
#include <random>

#include "shared/env/obstacle_env.h"
#include "shared/search/search.h"

namespace mmrl::test {

inline const Database& env_database() {
  static const Database db = build_default_database(7, 3.0f, true);
  return db;
}

// An obstacle disc for hand-built scenes.
inline Obstacle disc(const Vec2& p, float r, const Vec2& v = Vec2::Zero()) {
  Obstacle o;
  o.position = p;
  o.velocity = v;
  o.radius = r;
  return o;
}

inline const SearchIndex& env_index() {
  static const SearchIndex index(env_database());
  return index;
}

// A start with the character walking (so its trajectory points lie ahead of it): reset with seed,
// seed + 1, ... until the frame playing moves faster than 0.8 m/s.
inline ObstacleEnv& walking_start(ObstacleEnv& env, uint64_t seed) {
  for (uint64_t s = seed;; ++s) {
    std::mt19937_64 rng(s);
    env.reset(rng);
    if (env.matcher().database().root_velocities[env.matcher().frame()].norm() > 0.8f) return env;
  }
}

// Walking start at the origin facing +Z, one disc on the straight line to a goal 5 m ahead.
inline ObstacleEnv blocked_scene() {
  ObstacleEnv env(env_database(), env_index());
  walking_start(env, 1);
  env.matcher().reset(env.matcher().frame(), Vec3::Zero(), 0.0f);
  env.set_scene({disc(Vec2(0.0f, 2.5f), 0.6f)}, Vec3(0.0f, 0.0f, 5.0f));
  return env;
}

}  // namespace mmrl::test
