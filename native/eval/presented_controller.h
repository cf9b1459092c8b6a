#pragma once
// A policy controller that observes far goals as the page presents them (shared/env/click_target.h:
// the goal clamped to `distance` metres along its direction), so `mmrl eval` plays the page's rule.
#include "native/eval/evaluate.h"

namespace mmrl::eval {

// distance <= 0 returns the controller unchanged.
Controller with_goal_presentation(Controller inner, float distance);

}  // namespace mmrl::eval
