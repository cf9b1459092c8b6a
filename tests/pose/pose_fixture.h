#pragma once
// A small synthesized database (2 minutes, mirrored) and its index, shared by the pose tests, and a walk
// through it: the plane task in full pose, the baseline controller heading for goal after goal.
#include <functional>
#include <random>

#include "shared/db/database_sources.h"
#include "shared/env/baseline.h"
#include "shared/env/plane_env.h"
#include "shared/search/search.h"

namespace mmrl::test {

inline const Database& pose_db() {
  static const Database db = build_default_database(3, 2.0f, true);
  return db;
}
inline const SearchIndex& pose_index() {
  static const SearchIndex index(pose_db());
  return index;
}

// Plays `seconds` of baseline walking (a new goal 2-6 m away whenever one is reached), calling
// frame(matcher, dt) after each database frame.
inline void baseline_walk(float seconds, uint64_t seed, const std::function<void(const Matcher&, float)>& frame) {
  PlaneEnvConfig c;
  c.matcher.full_pose = true;
  PlaneEnv env(pose_db(), pose_index(), c);
  std::mt19937_64 rng(seed);
  env.reset(rng);
  std::uniform_real_distribution<float> angle(-3.14159f, 3.14159f), dist(2.0f, 6.0f);
  const float dt = 1.0f / pose_db().fps;
  float action[12], query[27];
  for (float t = 0; t < seconds;) {
    if (env.goal_local().norm() < 0.6f) {
      const float a = angle(rng), d = dist(rng);
      const Vec3 p = env.matcher().root_position();
      env.set_goal(Vec3(p.x() + std::sin(a) * d, 0.0f, p.z() + std::cos(a) * d));
    }
    baseline_action(env.matcher(), env.goal(), BaselineConfig{}, action);
    StepInfo info;
    SearchResult s;
    if (env.begin_step(action, query, info)) s = pose_index().search(query);
    env.start_step(s, info);
    bool over = false;
    while (!over) {
      over = env.play_frame(info);
      frame(env.matcher(), dt);
      t += dt;
    }
  }
}

}  // namespace mmrl::test
