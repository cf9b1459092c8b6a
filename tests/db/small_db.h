#pragma once
// The small two-clip database the serialization and value-check tests write, damage and read back.
#include "shared/db/database.h"
#include "test_motion.h"

namespace mmrl::test {

inline Database small_db() {
  Motion m;
  m.skeleton = leg_skeleton();
  m.clips.push_back(varied_walk(m.skeleton, 200, 0.2f));
  m.clips.push_back(straight_walk(m.skeleton, 120, 1.0f, 1.0f));
  DatabaseBuildOptions o;
  o.mirror = false;
  return build_database(m, leg_roles(), o);
}

}  // namespace mmrl::test
