#pragma once
// The BVH file as written: hierarchy + channel data, before any unit/axis/rate handling.
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/anim/types.h"

namespace mmrl {

// Scale channels (some exporters write 9 per joint) are parsed and kept, and ignored by the importer.
enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation, Xscale, Yscale, Zscale };

const char* bvh_channel_name(BvhChannel c);

struct BvhJoint {
  std::string name;                  // End Sites are named "<parent>_End"
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<BvhChannel> channels;  // in file order; empty for End Sites
  bool end_site = false;
  int channel_offset = 0;            // index of this joint's first channel in a frame row
};

struct BvhDocument {
  std::vector<BvhJoint> joints;      // parents before children, file order
  int channel_count = 0;             // values per frame row
  int frames = 0;
  double frame_time = 1.0 / 60.0;    // seconds
  std::vector<double> data;          // frames * channel_count, raw file values (degrees, file units)

  double value(int frame, int channel) const { return data[static_cast<size_t>(frame) * channel_count + channel]; }
};

// Bounds every input is held to, so a hostile or careless file is refused before it allocates:
// rates from 1 to 10,000 frames per second, and at most kMaxClipFrames frames or kMaxClipJointFrames
// (frames x joints, ~1 GB of pose arrays) per clip after resampling.
constexpr double kMinFrameTime = 1e-4, kMaxFrameTime = 1.0;  // seconds
constexpr long kMaxClipFrames = 1000000;                      // 4.6 hours at 60 fps
constexpr long kMaxClipJointFrames = 1L << 25;

// Thrown for malformed input; what() reads "file:line: expected X, found Y".
struct BvhError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace mmrl
