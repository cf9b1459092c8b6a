#include "shared/env/motion_terms.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mmrl {

void validate(const MotionTerms& t, const char* who) {
  auto need = [&](float v, const char* name) {
    if (!(v >= 0.0f) || !std::isfinite(v)) throw std::invalid_argument(std::string(who) + ": " + name + " must be >= 0");
  };
  need(t.transition_penalty, "transition_penalty");
  need(t.yaw_rate_penalty, "yaw_rate_penalty");
  need(t.yaw_rate_limit, "yaw_rate_limit");
  need(t.arrival_speed_penalty, "arrival_speed_penalty");
}

}  // namespace mmrl
