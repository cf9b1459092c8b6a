#include "shared/env/arrival.h"

#include <cmath>

#include "shared/env/action_codec.h"

namespace mmrl {

void arrival_action(const Matcher& m, const Vec3& world_goal, const ArrivalRule& rule, float* action12) {
  Vec3 g = m.to_local(world_goal);
  Vec2 at(g.x(), g.z());
  if (at.norm() > rule.reach) at *= rule.reach / at.norm();
  float raw[ActionLayout::kSize];
  for (int i = 0; i < 3; ++i) {
    raw[2 * i] = at.x();
    raw[2 * i + 1] = at.y();
    raw[6 + 2 * i] = 0.0f;  // facing +Z: the root's own
    raw[6 + 2 * i + 1] = 1.0f;
  }
  encode_action(m.database(), raw, action12);
}

}  // namespace mmrl
