#pragma once
// The 12 normalized trajectory numbers of a query from a desired future path in world space.
#include "shared/matcher/matcher.h"

namespace mmrl {

// positions/directions: world root positions and facing directions at +20, +40, +60 frames.
// Expressed in the matcher's current root frame (x, z) and normalized with the database's
// feature mean/scale, like the trajectory part of the database features.
void trajectory_query(const Matcher& m, const Vec3 positions[3], const Vec3 directions[3], float out12[12]);

// Inverse for display: the 12 normalized numbers -> local (x, z) positions and directions (raw units).
void trajectory_local(const Database& db, const float* trajectory12, Vec2 positions[3], Vec2 directions[3]);

}  // namespace mmrl
