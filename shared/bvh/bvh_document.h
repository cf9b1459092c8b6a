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

// Thrown for malformed input; what() reads "file:line: expected X, found Y".
struct BvhError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace mmrl
