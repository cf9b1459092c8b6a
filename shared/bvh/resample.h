#pragma once
#include "shared/anim/skeleton.h"

namespace mmrl {

// Resamples a clip to `target_fps` over the same duration: rotations slerp, positions lerp
// between the two nearest source frames. (frames-1)/fps seconds give round((frames-1)*target/fps)+1 frames.
Clip resample_clip(const Clip& clip, int joints, double target_fps);

}  // namespace mmrl
