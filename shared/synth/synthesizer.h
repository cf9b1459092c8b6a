#pragma once
// Procedural locomotion: the project's default motion data. Randomized, smoothly varying root
// paths drive a footstep planner, two-bone leg IK and a procedural upper body; the result is a set
// of BVH documents (centimetres, Y up, 60 fps, MotionBuilder joint names) that go through the same
// importer as real mocap. Core-only (C++17 + Eigen) so it also runs in WebAssembly.
#include <cstdint>
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/bvh_document.h"

namespace mmrl {

struct SynthOptions {
  uint64_t seed = 1;
  double minutes = 10.0;      // total length; the last clip is shortened to fit (at least 10 s)
  double clip_seconds = 40.0; // length of each clip
  double fps = 60.0;
};

// A labelled stretch of a clip, so tests and tools know what the controller was asked to do.
struct SynthSegment {
  std::string kind;   // idle, walk, run, curve, turn, spot_turn, backward, sidestep, start, stop
  int first = 0;      // frames [first, last)
  int last = 0;
  double speed = 0.0;     // target speed, m/s
  double turn_deg = 0.0;  // commanded heading change (turn, spot_turn, curve), degrees, + = to the left
};

struct SynthClip {
  std::string name;
  BvhDocument bvh;
  std::vector<SynthSegment> segments;
};

std::vector<SynthClip> synthesize_locomotion(const SynthOptions& options);

// The rest skeleton (metres, T-pose, facing +Z, +X is the character's left). The BVH documents use
// the same hierarchy in centimetres plus End Sites ("<parent>_End").
Skeleton synth_skeleton();

// Centimetres per metre in the synthesized BVH files.
constexpr double kSynthBvhScale = 100.0;

}  // namespace mmrl
