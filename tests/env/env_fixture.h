#pragma once
// One small default database (3 minutes, synthesized) and its index, shared by the env tests.
#include "shared/db/database_sources.h"
#include <cmath>
#include <random>
#include <vector>

#include "shared/db/features.h"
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

// One RL step of `env`, split as Env::step plays it, with what the motion terms charge for it:
// `jump` = sum over c's 15 dims of (c after the step's transition - c before)^2, `yaw_over` = mean over
// the step's frames of (|yaw rate| - yaw_limit)^2 where positive.
struct MeasuredStep {
  StepInfo info;
  double jump = 0.0, yaw_over = 0.0;
};
inline MeasuredStep step_measuring_terms(Env& env, const float* action, float yaw_limit) {
  MeasuredStep m;
  const Database& db = env.matcher().database();
  const std::vector<float> before(env.matcher().current_feature(),
                                  env.matcher().current_feature() + feature::kCharacterDims);
  float query[feature::kDims];
  if (!env.begin_step(action, query, m.info)) return m;
  env.start_step(env.search_index()->search(query), m.info);
  const float* c = env.matcher().current_feature();
  for (int k = 0; k < feature::kCharacterDims; ++k) m.jump += (c[k] - before[k]) * (c[k] - before[k]);
  int frames = 0;
  bool over = false;
  do {
    over = env.play_frame(m.info);
    const double w = std::abs(db.root_angular_velocities[env.matcher().frame()].y());
    if (w > yaw_limit) m.yaw_over += (w - yaw_limit) * (w - yaw_limit);
    ++frames;
  } while (!over);
  m.yaw_over /= frames;
  return m;
}

}  // namespace mmrl::test
