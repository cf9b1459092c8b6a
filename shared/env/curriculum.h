#pragma once
// The curriculum of the obstacle task (paper): levels 0..10. Level k moves the obstacles at
// k * 10% of their speed and samples the goal in a (5 + 0.5 k) m square around the start.
// After each training iteration the level goes up by one when more than 40% of the episodes
// that ended in that iteration succeeded (capped at 10). Without curriculum: level 10 throughout.
namespace mmrl {

constexpr int kCurriculumMaxLevel = 10;

struct CurriculumLevel {
  float speed_factor = 1.0f;  // multiplies every obstacle's speed
  float goal_area = 10.0f;    // side of the goal square, metres
};

CurriculumLevel curriculum_level(int level);  // throws std::invalid_argument outside 0..10

struct Curriculum {
  bool enabled = true;
  float promote_above = 0.4f;  // success ratio that must be exceeded (strictly)
  int level = 0;

  explicit Curriculum(bool enabled_ = true) : enabled(enabled_), level(enabled_ ? 0 : kCurriculumMaxLevel) {}
  // One training iteration's outcome; returns true when it promoted.
  bool end_iteration(double success_ratio);
  bool end_iteration(int episodes_ended, int successes);  // 0 episodes: no promotion
  void set_level(int l);  // restore (checkpoint); throws outside 0..10
};

}  // namespace mmrl
