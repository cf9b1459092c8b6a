#include <cmath>
#include <stdexcept>

#include "shared/bvh/bvh_writer.h"

namespace mmrl {

BvhDocument make_bvh_document(const Skeleton& skeleton, const Clip& clip, double units_per_metre) {
  const int J = skeleton.size();
  if (J == 0) throw std::invalid_argument("make_bvh_document: empty skeleton");
  if (clip.frames <= 0 || !(clip.fps > 0.0f)) throw std::invalid_argument("make_bvh_document: clip has no frames or rate");
  if (clip.positions.size() != static_cast<size_t>(clip.frames) * J ||
      clip.rotations.size() != static_cast<size_t>(clip.frames) * J)
    throw std::invalid_argument("make_bvh_document: clip '" + clip.name + "' does not match the skeleton");
  for (int j = 0; j < J; ++j)
    if (skeleton.parents[j] >= j || (j > 0 && skeleton.parents[j] < 0) || (j == 0 && skeleton.parents[0] != -1))
      throw std::invalid_argument("make_bvh_document: joint '" + skeleton.names[j] + "' has a bad parent");

  // BVH nests children inside parents, so joints must be depth-first; reorder if the skeleton is not.
  std::vector<std::vector<int>> children(J);
  for (int j = 1; j < J; ++j) children[skeleton.parents[j]].push_back(j);
  std::vector<int> order, stack{0};
  while (!stack.empty()) {
    int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    for (auto it = children[j].rbegin(); it != children[j].rend(); ++it) stack.push_back(*it);
  }
  std::vector<int> new_index(J);
  for (int i = 0; i < J; ++i) new_index[order[i]] = i;

  BvhDocument doc;
  doc.frames = clip.frames;
  doc.frame_time = 1.0 / clip.fps;
  std::vector<bool> moves(J, false);
  for (int f = 0; f < clip.frames; ++f)
    for (int j = 1; j < J; ++j)
      if ((clip.position(f, j, J) - skeleton.offsets[j]).norm() > 1e-6f) moves[j] = true;
  const std::vector<BvhChannel> pos = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition};
  const std::vector<BvhChannel> rot = {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
  for (int j : order) {
    BvhJoint b;
    b.name = skeleton.names[j];
    b.parent = j == 0 ? -1 : new_index[skeleton.parents[j]];
    b.offset = skeleton.offsets[j].cast<double>() * units_per_metre;
    if (j == 0 || moves[j]) b.channels = pos;
    b.channels.insert(b.channels.end(), rot.begin(), rot.end());
    b.channel_offset = doc.channel_count;
    doc.channel_count += static_cast<int>(b.channels.size());
    doc.joints.push_back(std::move(b));
  }
  doc.data.reserve(static_cast<size_t>(doc.frames) * doc.channel_count);
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  for (int f = 0; f < clip.frames; ++f)
    for (int j : order) {
      if (j == 0 || moves[j])
        for (int k = 0; k < 3; ++k) doc.data.push_back(clip.position(f, j, J)[k] * units_per_metre);
      // R = Rz * Rx * Ry, matching the channel order written above.
      Eigen::Vector3d e = clip.rotation(f, j, J).cast<double>().normalized().toRotationMatrix().eulerAngles(2, 0, 1);
      for (int k = 0; k < 3; ++k) doc.data.push_back(e[k] * kDeg);
    }
  return doc;
}

}  // namespace mmrl
