#include "shared/bvh/bvh_pose.h"

#include <algorithm>
#include <cmath>

namespace mmrl {

Quat bvh_rotation(const std::vector<BvhChannel>& channels, const double* values) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (size_t c = 0; c < channels.size(); ++c) {
    Eigen::Vector3d axis;
    switch (channels[c]) {
      case BvhChannel::Xrotation: axis = Eigen::Vector3d::UnitX(); break;
      case BvhChannel::Yrotation: axis = Eigen::Vector3d::UnitY(); break;
      case BvhChannel::Zrotation: axis = Eigen::Vector3d::UnitZ(); break;
      default: continue;
    }
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(values[c] * kDeg, axis));
  }
  return q.normalized().cast<float>();
}

void validate_bvh(const BvhDocument& doc, const std::string& name) {
  auto fail = [&](const std::string& what) { throw BvhError(name + ": " + what); };
  if (doc.joints.empty()) fail("no joints");
  int roots = 0;
  for (size_t j = 0; j < doc.joints.size(); ++j) {
    const BvhJoint& b = doc.joints[j];
    if (b.parent < 0) ++roots;
    if (b.parent >= static_cast<int>(j)) fail("joint '" + b.name + "' comes before its parent");
    if (b.parent < 0 && b.end_site) fail("End Site '" + b.name + "' has no parent");
    if (b.channel_offset < 0 || b.channel_offset + static_cast<int>(b.channels.size()) > doc.channel_count)
      fail("channels of joint '" + b.name + "' lie outside the frame row");
  }
  if (roots != 1) fail("expected one ROOT hierarchy, found " + std::to_string(roots));
  if (doc.frames <= 0) fail("expected at least one frame, found " + std::to_string(doc.frames));
  if (doc.frames > kMaxClipFrames || static_cast<double>(doc.frames) * doc.joints.size() > kMaxClipJointFrames)
    fail(std::to_string(doc.frames) + " frames x " + std::to_string(doc.joints.size()) +
         " joints is more than a clip may hold (" + std::to_string(kMaxClipFrames) + " frames, " +
         std::to_string(kMaxClipJointFrames) + " frames x joints)");
  if (!(doc.frame_time >= kMinFrameTime && doc.frame_time <= kMaxFrameTime))
    fail("frame time " + std::to_string(doc.frame_time) + " s is outside 0.0001..1 s (10000..1 frames per second)");
  if (doc.data.size() != static_cast<size_t>(doc.frames) * doc.channel_count)
    fail("expected " + std::to_string(static_cast<size_t>(doc.frames) * doc.channel_count) + " values, found " +
         std::to_string(doc.data.size()));
}

Skeleton bvh_skeleton(const BvhDocument& doc, std::vector<int>* doc_index, const std::vector<int>& keep_end_sites) {
  Skeleton s;
  std::vector<int> kept(doc.joints.size(), -1);
  std::vector<int> index;
  for (size_t j = 0; j < doc.joints.size(); ++j) {
    const BvhJoint& b = doc.joints[j];
    if (b.end_site && std::find(keep_end_sites.begin(), keep_end_sites.end(), static_cast<int>(j)) == keep_end_sites.end())
      continue;
    kept[j] = s.size();
    index.push_back(static_cast<int>(j));
    s.names.push_back(b.name);
    s.parents.push_back(b.parent < 0 ? -1 : kept[b.parent]);
    s.offsets.push_back(b.offset.cast<float>());
  }
  if (doc_index) *doc_index = index;
  return s;
}

Clip bvh_clip(const BvhDocument& doc, const Skeleton& skeleton, const std::vector<int>& doc_index) {
  const int J = skeleton.size();
  Clip c;
  c.fps = static_cast<float>(1.0 / doc.frame_time);
  c.frames = doc.frames;
  c.positions.resize(static_cast<size_t>(doc.frames) * J);
  c.rotations.resize(static_cast<size_t>(doc.frames) * J);
  for (int f = 0; f < doc.frames; ++f) {
    const double* row = &doc.data[static_cast<size_t>(f) * doc.channel_count];
    for (int j = 0; j < J; ++j) {
      const BvhJoint& b = doc.joints[doc_index[j]];
      const double* v = row + b.channel_offset;
      Eigen::Vector3d p = b.offset;
      for (size_t k = 0; k < b.channels.size(); ++k) {
        switch (b.channels[k]) {
          case BvhChannel::Xposition: p.x() = v[k]; break;
          case BvhChannel::Yposition: p.y() = v[k]; break;
          case BvhChannel::Zposition: p.z() = v[k]; break;
          default: break;
        }
      }
      c.positions[static_cast<size_t>(f) * J + j] = p.cast<float>();
      c.rotations[static_cast<size_t>(f) * J + j] = bvh_rotation(b.channels, v);
    }
  }
  return c;
}

}  // namespace mmrl
