#include "shared/bvh/resample.h"

#include <cmath>
#include <stdexcept>

#include "shared/anim/quat.h"
#include "shared/bvh/bvh_document.h"

namespace mmrl {

Clip resample_clip(const Clip& clip, int joints, double target_fps) {
  if (!(target_fps > 0.0)) throw std::invalid_argument("resample_clip: target fps must be positive");
  if (!(clip.fps > 0.0f)) throw std::invalid_argument("resample_clip: clip '" + clip.name + "' has no frame rate");
  if (clip.frames <= 0) throw std::invalid_argument("resample_clip: clip '" + clip.name + "' has no frames");
  const size_t J = static_cast<size_t>(joints);
  if (clip.positions.size() != clip.frames * J || clip.rotations.size() != clip.frames * J)
    throw std::invalid_argument("resample_clip: clip '" + clip.name + "' arrays do not match frames x joints");
  const double ratio = clip.fps / target_fps;  // source frames per output frame
  const double want = std::round((clip.frames - 1) / ratio) + 1;
  if (!std::isfinite(ratio) || !(ratio > 0.0) || !(want <= kMaxClipFrames) || want * J > kMaxClipJointFrames)
    throw std::invalid_argument("resample_clip: clip '" + clip.name + "' would have " + std::to_string(want) +
                                " frames at " + std::to_string(target_fps) + " fps (at most " +
                                std::to_string(kMaxClipFrames) + " frames, " + std::to_string(kMaxClipJointFrames) +
                                " frames x joints)");
  const int out_frames = static_cast<int>(want);
  Clip out;
  out.name = clip.name;
  out.fps = static_cast<float>(target_fps);
  out.frames = out_frames;
  out.positions.resize(static_cast<size_t>(out_frames) * J);
  out.rotations.resize(static_cast<size_t>(out_frames) * J);
  for (int i = 0; i < out_frames; ++i) {
    double src = std::min(i * ratio, static_cast<double>(clip.frames - 1));
    int a = static_cast<int>(std::floor(src));
    int b = std::min(a + 1, clip.frames - 1);
    float t = static_cast<float>(src - a);
    if (t < 1e-6f) b = a;  // exact source frame: copy, no rounding through slerp
    for (size_t j = 0; j < J; ++j) {
      const size_t ia = a * J + j, ib = b * J + j, io = i * J + j;
      out.positions[io] = (1.0f - t) * clip.positions[ia] + t * clip.positions[ib];
      out.rotations[io] = a == b ? clip.rotations[ia] : quat_slerp(clip.rotations[ia], clip.rotations[ib], t);
    }
  }
  return out;
}

}  // namespace mmrl
