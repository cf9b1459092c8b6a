#pragma once
// One 10-minute synthesis shared by the tests of this executable (it takes well under a second).
#include <vector>

#include "synth_test_util.h"

namespace mmrl::test {

struct SynthData {
  std::vector<SynthClip> clips;
  std::vector<WorldTrack> tracks;
};

inline const SynthData& default_synth() {
  static const SynthData data = [] {
    SynthData d;
    d.clips = synthesize_locomotion(SynthOptions{});
    for (const SynthClip& c : d.clips) d.tracks.push_back(world_track(c.bvh));
    return d;
  }();
  return data;
}

inline double horizontal(const Vec3& v) { return std::sqrt(v.x() * v.x() + v.z() * v.z()); }

}  // namespace mmrl::test
