#include <cmath>
#include <stdexcept>

#include "shared/bvh/bvh_import.h"
#include "shared/bvh/side_names.h"

namespace mmrl {

namespace {
// Reflection across the YZ plane: x -> -x; a rotation R becomes S R S, i.e. (w, x, y, z) -> (w, x, -y, -z).
Vec3 reflect(const Vec3& p) { return Vec3(-p.x(), p.y(), p.z()); }
Quat reflect(const Quat& q) { return Quat(q.w(), q.x(), -q.y(), -q.z()); }
}  // namespace

std::vector<int> mirror_map(const Skeleton& skeleton) {
  std::vector<int> m(skeleton.size());
  for (int j = 0; j < skeleton.size(); ++j) {
    m[j] = j;
    for (const std::string& other : mirrored_names(skeleton.names[j])) {
      int k = skeleton.find(other);
      if (k >= 0 && k != j) {
        m[j] = k;
        break;
      }
    }
  }
  // Keep the map an involution: a pairing only one side agrees on is dropped.
  for (int j = 0; j < skeleton.size(); ++j)
    if (m[m[j]] != j) m[j] = j;
  return m;
}

float mirror_asymmetry(const Skeleton& skeleton) {
  std::vector<int> m = mirror_map(skeleton);
  float worst = 0.0f;
  for (int j = 0; j < skeleton.size(); ++j) {
    worst = std::max(worst, (reflect(skeleton.offsets[m[j]]) - skeleton.offsets[j]).norm());
    int p = skeleton.parents[j], mp = skeleton.parents[m[j]];
    if ((p < 0) != (mp < 0) || (p >= 0 && m[p] != mp)) return INFINITY;  // partners hang off non-partners
  }
  return worst;
}

Clip mirror_clip(const Skeleton& skeleton, const Clip& clip) {
  const int J = skeleton.size();
  if (clip.positions.size() != static_cast<size_t>(clip.frames) * J ||
      clip.rotations.size() != static_cast<size_t>(clip.frames) * J)
    throw std::invalid_argument("mirror_clip: clip '" + clip.name + "' does not match the skeleton's " +
                                std::to_string(J) + " joints");
  std::vector<int> m = mirror_map(skeleton);
  Clip out = clip;
  out.name = clip.name + "_mirror";
  for (int f = 0; f < clip.frames; ++f)
    for (int j = 0; j < J; ++j) {
      const size_t dst = static_cast<size_t>(f) * J + j, src = static_cast<size_t>(f) * J + m[j];
      out.positions[dst] = reflect(clip.positions[src]);
      out.rotations[dst] = reflect(clip.rotations[src]);
    }
  return out;
}

}  // namespace mmrl
