#pragma once
// One small default database (3 minutes, synthesized) and its index, shared by the env tests.
#include "shared/db/database_sources.h"
#include "shared/env/obstacle_field.h"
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

}  // namespace mmrl::test
