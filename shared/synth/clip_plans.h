#pragma once
// Scripts for the controller: dedicated clips (starts/stops, turns, turning on the spot, runs, curves,
// speed changes, backward and side steps) and random wandering, each starting from standing.
#include <string>
#include <vector>

#include "shared/anim/rng.h"
#include "shared/synth/root_path.h"

namespace mmrl::synth {

using Rng = rng::Stream;

struct ClipPlan {
  std::string name;
  std::vector<Command> commands;
};

// Names of the dedicated clips, in the order they are produced (wander clips follow).
const std::vector<std::string>& dedicated_clip_names();

// Commands covering at least `seconds` for the clip named `name` ("wander_N" for random ones).
ClipPlan plan_clip(const std::string& name, double seconds, Rng& rng);

}  // namespace mmrl::synth
