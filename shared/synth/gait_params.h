#pragma once
// Speed-dependent gait parameters (walk ~ 0.8-1.8 m/s, run ~ 2.5-4 m/s), blended by the run factor g.
#include "shared/synth/math_util.h"

namespace mmrl::synth {

// 0 = walk, 1 = run; people switch gait around 2 m/s.
inline double run_factor(double speed) { return smoothstep(1.9, 2.4, speed); }

// Steps per second (two steps per cycle).
inline double cadence(double speed, double g) {
  const double walk = std::max(1.5, std::min(2.1, 1.55 + (speed - 0.8) * 0.5));
  const double run = std::max(2.6, std::min(3.2, 2.6 + (speed - 2.5) * 0.4));
  return lerp(walk, run, g);
}

// Fraction of a cycle a foot is on the ground: > 0.5 gives double support, < 0.5 a flight phase.
inline double duty_factor(double speed, double g) {
  const double walk = std::max(0.57, std::min(0.63, 0.62 - 0.04 * (speed - 0.8)));
  const double run = std::max(0.32, std::min(0.40, 0.40 - 0.05 * (speed - 2.5)));
  return lerp(walk, run, g);
}

// Ankle lift above the straight line between footholds, metres.
inline double swing_clearance(double speed, double g) {
  const double walk = 0.10 + 0.03 * std::min(speed, 1.8);
  const double run = 0.22 + 0.04 * clamp01((speed - 2.5) / 1.5);
  return lerp(walk, run, g);
}

// Half distance between the feet across the walking line.
inline double step_half_width(double g) { return lerp(0.075, 0.05, g); }
constexpr double kIdleHalfWidth = 0.11;
constexpr double kToeOut = 6.0 * kDeg;

}  // namespace mmrl::synth
