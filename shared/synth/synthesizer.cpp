#include "shared/synth/synthesizer.h"

#include <cmath>
#include <stdexcept>

#include "shared/synth/bvh_encode.h"
#include "shared/synth/clip_plans.h"

namespace mmrl {

using namespace synth;

namespace {

// Independent, well-mixed stream per clip.
uint64_t clip_seed(uint64_t seed, uint64_t index) {
  uint64_t state = seed + 0x9E3779B97F4A7C15ull * index;
  return rng::splitmix64(state);
}

SynthClip make_clip(const std::string& name, double seconds, uint64_t seed, double fps, const Skeleton& skeleton) {
  Rng rng(seed);
  const ClipPlan plan = plan_clip(name, seconds, rng);
  const int frames = static_cast<int>(std::lround(seconds * fps));
  const int simulated = frames + static_cast<int>(2.0 * fps);  // tail so the last steps complete
  SynthClip clip;
  clip.name = name;
  std::vector<RootFrame> root = simulate_root(plan.commands, fps, simulated, &clip.segments);
  const GaitPlan gait = plan_gait(root, fps);
  const auto feet = foot_motion(gait, fps, simulated);
  IdleStyle style;
  style.sway_period = rng.uniform(4.0, 7.0);
  style.sway_phase = rng.uniform(0.0, 2.0 * kPi);
  style.look_phase = rng.uniform(0.0, 2.0 * kPi);
  style.breath_period = rng.uniform(3.5, 4.5);
  BodyFrames body = body_pose(root, gait, feet, fps, style);
  body.hips.resize(static_cast<size_t>(frames));
  body.local.resize(static_cast<size_t>(frames) * kJointCount);
  clip.bvh = encode_bvh(skeleton, body, fps);
  std::vector<SynthSegment> kept;
  for (SynthSegment s : clip.segments) {
    if (s.first >= frames) break;
    s.last = std::min(s.last, frames);
    if (s.last > s.first) kept.push_back(s);
  }
  clip.segments = kept;
  return clip;
}

}  // namespace

std::vector<SynthClip> synthesize_locomotion(const SynthOptions& options) {
  if (!(options.minutes > 0.0) || options.minutes > 600.0)
    throw std::invalid_argument("synth: minutes must be in (0, 600], got " + std::to_string(options.minutes));
  if (!(options.clip_seconds >= 10.0) || options.clip_seconds > 3600.0)
    throw std::invalid_argument("synth: clip_seconds must be in [10, 3600], got " + std::to_string(options.clip_seconds));
  if (!(options.fps >= 10.0) || options.fps > 240.0)
    throw std::invalid_argument("synth: fps must be in [10, 240], got " + std::to_string(options.fps));

  const Skeleton skeleton = synth_skeleton();
  const double total = options.minutes * 60.0;
  const auto& dedicated = dedicated_clip_names();
  std::vector<SynthClip> clips;
  double done = 0.0;
  for (size_t i = 0; done < total - 1e-9; ++i) {
    const std::string name = i < dedicated.size() ? dedicated[i] : "wander_" + std::to_string(i - dedicated.size() + 1);
    double seconds = std::min(options.clip_seconds, total - done);
    seconds = std::max(seconds, 10.0);
    clips.push_back(make_clip(name, seconds, clip_seed(options.seed, i), options.fps, skeleton));
    done += clips.back().bvh.frames / options.fps;
  }
  return clips;
}

}  // namespace mmrl
