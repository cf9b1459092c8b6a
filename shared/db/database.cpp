#include "shared/db/database.h"

#include <algorithm>
#include <stdexcept>

namespace mmrl {

int Database::clip_of(int frame) const {
  if (frame < 0 || frame >= frames)
    throw std::out_of_range("Database::clip_of: frame " + std::to_string(frame) + " outside [0, " +
                            std::to_string(frames) + ")");
  // range_starts is increasing: the clip is the last start <= frame.
  auto it = std::upper_bound(range_starts.begin(), range_starts.end(), frame);
  return static_cast<int>(it - range_starts.begin()) - 1;
}

template <class T>
static size_t vec_bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

size_t Database::bytes() const {
  size_t b = sizeof(Database);
  b += vec_bytes(skeleton.parents) + vec_bytes(skeleton.offsets);
  for (const auto& n : skeleton.names) b += sizeof(std::string) + n.size();
  for (const auto& n : clip_names) b += sizeof(std::string) + n.size();
  b += vec_bytes(range_starts) + vec_bytes(range_stops);
  b += vec_bytes(rotations) + vec_bytes(hip_positions) + vec_bytes(root_positions) + vec_bytes(root_rotations);
  b += vec_bytes(root_velocities) + vec_bytes(root_angular_velocities) + vec_bytes(contacts);
  b += vec_bytes(features) + vec_bytes(feature_min) + vec_bytes(feature_max) + vec_bytes(searchable);
  return b;
}

}  // namespace mmrl
