#pragma once
// What the character plays once it has reached its target, on either controller, until the next
// target: the query of coming to rest at the target, facing as it does. A policy never acts inside
// the success radius in training (its episodes end there), so it is not asked to act there when
// played either; the baseline's springs would keep circling the point.
#include "shared/matcher/matcher.h"

namespace mmrl {

struct ArrivalRule {
  float radius = 0.5f;   // m: the task's success radius; reaching it starts the arrival
  float reach = 0.6f;    // m: the query's future positions stop at most this far ahead
};

// The 12 normalized trajectory numbers: every future position on the target (clamped to `reach`
// in the root frame), every future facing the current one.
void arrival_action(const Matcher& m, const Vec3& world_goal, const ArrivalRule& rule, float* action12);

}  // namespace mmrl
