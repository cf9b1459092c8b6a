#pragma once
// Foot contact labels of one clip: a foot is on the ground when one of its contact points
// (ankle, toe) is both low (within `height` of that point's robust lowest height in the clip, over
// both feet: ground.h) and slow (speed below `speed`); a median filter then removes one-frame flickers.
#include <array>
#include <cstdint>
#include <vector>

#include "shared/anim/types.h"

namespace mmrl {

struct FootPoints {
  // points[k][f]: world position of contact point k (0 = foot/ankle, 1 = toe, optional) at frame f.
  std::vector<std::vector<Vec3>> points;
};

std::vector<std::array<uint8_t, 2>> compute_contacts(const FootPoints& left, const FootPoints& right, float fps,
                                                     float height, float speed, int median_width = 5,
                                                     bool horizontal_speed = false);

// Contacts of a clip whose root moves at `mean_root_speed` (m/s): compute_contacts as configured, and where a
// running clip (over 1.5 m/s) gets fewer than 15% of frames on a foot that way - its stances last a few
// frames, its planted feet roll - again with the horizontal speed, a threshold of 10% of the root's speed
// and a 5-frame filter. `*running` (optional) says whether the second criterion was used.
std::vector<std::array<uint8_t, 2>> clip_contacts(const FootPoints& left, const FootPoints& right, float fps,
                                                  float height, float speed, int median_width, float mean_root_speed,
                                                  bool* running = nullptr);

// Central-difference speeds (m/s) of a series, one-sided at the ends.
std::vector<float> series_speeds(const std::vector<Vec3>& p, float fps, bool horizontal = false);

}  // namespace mmrl
