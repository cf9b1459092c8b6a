#pragma once
#include <string>
#include <vector>

#include "shared/anim/types.h"

namespace mmrl {

// A joint hierarchy. Parents come before children (parents[j] < j); parents[0] == -1.
struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<Vec3> offsets;  // rest local translation, metres

  int size() const { return static_cast<int>(names.size()); }
  int find(const std::string& name) const;  // -1 when absent
};

// One contiguous take. Local (parent-relative) pose per frame, row-major [frame][joint].
struct Clip {
  std::string name;
  float fps = 60.0f;
  int frames = 0;
  std::vector<Vec3> positions;  // frames * joints; non-root joints normally equal their offset
  std::vector<Quat> rotations;  // frames * joints

  const Vec3& position(int f, int j, int joints) const { return positions[static_cast<size_t>(f) * joints + j]; }
  const Quat& rotation(int f, int j, int joints) const { return rotations[static_cast<size_t>(f) * joints + j]; }
};

// A set of clips sharing one skeleton (what the importer and synthesizer produce).
struct Motion {
  Skeleton skeleton;
  std::vector<Clip> clips;
};

}  // namespace mmrl
