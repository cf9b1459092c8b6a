#pragma once
// The root controller: a list of commands (what a player would do with a gamepad) simulated with
// Holden-style springs into a smooth ground path with facing, at the output frame rate.
#include <string>
#include <vector>

#include "shared/synth/math_util.h"
#include "shared/synth/synthesizer.h"

namespace mmrl::synth {

struct Command {
  std::string kind = "idle";   // segment label (see SynthSegment)
  double duration = 1.0;       // seconds
  double speed = 0.0;          // desired speed, m/s
  double move_dir = 0.0;       // velocity direction relative to facing (0 forward, pi back, +pi/2 left)
  double yaw_rate = 0.0;       // continuous facing change, rad/s (curves)
  double turn = 0.0;           // facing goal jump at the start of the command, rad (+ = left)
  double max_turn_rate = kPi;  // cap on how fast the facing goal is followed, rad/s
};

struct RootFrame {
  V3 pos = V3::Zero();   // on the ground (y = 0)
  V3 vel = V3::Zero();
  V3 acc = V3::Zero();
  double yaw = 0.0;      // facing, unwrapped
  double yaw_rate = 0.0;
};

// Simulates `frames` frames (commands past the end are ignored; the last one is held if they run out).
std::vector<RootFrame> simulate_root(const std::vector<Command>& commands, double fps, int frames,
                                     std::vector<SynthSegment>* segments);

// Root pose at a fractional frame index (clamped to the path).
RootFrame sample_root(const std::vector<RootFrame>& path, double frame);

}  // namespace mmrl::synth
