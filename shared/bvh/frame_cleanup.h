#pragma once
// Finding frames a capture file should not contribute: an added reference (T-)pose at frame 0,
// all-zero rows, frozen (repeated) frames at the start or end.
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/bvh_document.h"

namespace mmrl {

struct FrameCleanup {
  int first = 0, last = -1;        // kept range [first, last] of source frames
  int dropped_reference = 0;       // 0 or 1 (the first frame)
  int dropped_broken = 0;          // all-zero or frozen frames cut from the ends
  std::vector<int> repaired;       // all-zero frames inside the kept range (to be interpolated)
};

// How different two body poses are: mean joint displacement with the root's translation and rotation
// removed, as a fraction of the rest skeleton's extent (largest root-to-joint distance). Position-based so
// Euler noise on tiny end bones (fingers) does not count.
float pose_distance(const Skeleton& skeleton, const Clip& clip, int a, int b);

// Decides which frames to keep. `clip` is the document's frames converted to local poses on `skeleton`.
FrameCleanup find_clean_frames(const BvhDocument& doc, const Skeleton& skeleton, const Clip& clip,
                               bool remove_reference, bool remove_broken);

// Replaces each repaired frame by interpolation between the nearest good frames around it.
void repair_frames(Clip& clip, int joints, const std::vector<int>& frames);

}  // namespace mmrl
