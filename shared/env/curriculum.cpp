// Curriculum levels and the promotion rule.
#include "shared/env/curriculum.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mmrl {

CurriculumLevel curriculum_level(int level) {
  if (level < 0 || level > kCurriculumMaxLevel)
    throw std::invalid_argument("curriculum level " + std::to_string(level) + " is outside 0..10");
  CurriculumLevel l;
  l.speed_factor = 0.1f * static_cast<float>(level);
  l.goal_area = 5.0f + 0.5f * static_cast<float>(level);
  return l;
}

bool Curriculum::end_iteration(double success_ratio) {
  if (!std::isfinite(success_ratio)) throw std::invalid_argument("Curriculum: success ratio is not finite");
  if (!enabled || level >= kCurriculumMaxLevel || !(success_ratio > promote_above)) return false;
  ++level;
  return true;
}

bool Curriculum::end_iteration(int episodes_ended, int successes) {
  if (episodes_ended < 0 || successes < 0 || successes > episodes_ended)
    throw std::invalid_argument("Curriculum: need 0 <= successes <= episodes");
  if (episodes_ended == 0) return false;
  return end_iteration(static_cast<double>(successes) / episodes_ended);
}

void Curriculum::set_level(int l) {
  curriculum_level(l);  // range check
  level = l;
}

}  // namespace mmrl
