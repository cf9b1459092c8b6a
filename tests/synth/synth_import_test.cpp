// The synthesized BVH goes through the same text writer, parser and importer as real data.
#include <catch2/catch.hpp>

#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/bvh/role_map.h"
#include "synth_fixture.h"

using namespace mmrl;
using namespace mmrl::test;

TEST_CASE("synth BVH text imports to the same motion in metres", "[synth]") {
  const SynthData& d = default_synth();
  for (size_t c : {size_t(0), size_t(3)}) {
    const SynthClip& clip = d.clips[c];
    const BvhDocument parsed = parse_bvh(write_bvh(clip.bvh), clip.name + ".bvh");
    const ImportedClip imported = import_bvh(parsed, clip.name);
    INFO(clip.name);
    CHECK(imported.report.scale == Approx(0.01).epsilon(0.02));
    REQUIRE(imported.clip.frames == clip.bvh.frames);
    CHECK(imported.skeleton.size() == synth_skeleton().size());
    CHECK(find_roles(imported.skeleton).complete());
    // Same world joint positions as decoding the channels directly (to the file's printed precision).
    const WorldTrack& t = d.tracks[c];
    const int J = imported.skeleton.size();
    std::vector<Vec3> wp(J);
    std::vector<Quat> wr(J);
    double worst = 0.0;
    for (int f = 0; f < imported.clip.frames; f += 11) {
      clip_world_pose(imported.skeleton, imported.clip, f, wp.data(), wr.data());
      for (int j = 0; j < J; ++j) worst = std::max(worst, double((wp[j] - t.at(f, t.joint(imported.skeleton.names[j]))).norm()));
    }
    CHECK(worst < 2e-3);
  }
}
