#include "shared/synth/bvh_encode.h"

namespace mmrl::synth {

V3 euler_zxy(const Q& q) {
  const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
  const double sx = std::max(-1.0, std::min(1.0, m(2, 1)));
  const double x = std::asin(sx);
  double z, y;
  if (std::sqrt(m(2, 0) * m(2, 0) + m(2, 2) * m(2, 2)) > 1e-9) {
    z = std::atan2(-m(0, 1), m(1, 1));
    y = std::atan2(-m(2, 0), m(2, 2));
  } else {  // gimbal lock: only z +- y is defined; put it all in z
    y = 0.0;
    z = std::atan2(m(1, 0), m(0, 0));
  }
  return V3(z, x, y);
}

namespace {

// End Sites: where each chain ends, offset in the parent's frame (metres).
struct EndSite {
  int parent;
  V3 offset;
};

}  // namespace

BvhDocument encode_bvh(const Skeleton& skeleton, const BodyFrames& body, double fps) {
  const int J = skeleton.size();
  const std::vector<EndSite> ends = {
      {kHead, V3(0.0, 0.18, 0.0)},       {kLeftHand, V3(0.10, 0.0, 0.0)},    {kRightHand, V3(-0.10, 0.0, 0.0)},
      {kLeftToeBase, V3(0.0, 0.0, 0.06)}, {kRightToeBase, V3(0.0, 0.0, 0.06)}};
  BvhDocument doc;
  doc.frame_time = 1.0 / fps;
  // File order is depth-first; our joint order already is, with End Sites right after their joint.
  std::vector<int> doc_index(static_cast<size_t>(J), -1);
  int channels = 0;
  for (int j = 0; j < J; ++j) {
    BvhJoint b;
    b.name = skeleton.names[j];
    b.parent = skeleton.parents[j] < 0 ? -1 : doc_index[skeleton.parents[j]];
    // Skeleton offsets are floats; round to 0.1 mm so the file reads 10, not 10.0000001.
    b.offset = (skeleton.offsets[j].cast<double>() * kSynthBvhScale * 1e3).array().round() / 1e3;
    if (j == 0)
      b.channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition,
                    BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
    else
      b.channels = {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
    b.channel_offset = channels;
    channels += static_cast<int>(b.channels.size());
    doc_index[j] = static_cast<int>(doc.joints.size());
    doc.joints.push_back(b);
    for (const EndSite& e : ends) {
      if (e.parent != j) continue;
      BvhJoint s;
      s.name = b.name + "_End";
      s.parent = doc_index[j];
      s.offset = e.offset * kSynthBvhScale;
      s.end_site = true;
      s.channel_offset = channels;
      doc.joints.push_back(s);
    }
  }
  // Depth-first order needs each End Site before the next sibling chain: ours are leaves at chain ends.
  doc.channel_count = channels;
  doc.frames = static_cast<int>(body.hips.size());
  doc.data.resize(static_cast<size_t>(doc.frames) * channels);
  for (int f = 0; f < doc.frames; ++f) {
    double* row = &doc.data[static_cast<size_t>(f) * channels];
    const V3 p = body.hips[static_cast<size_t>(f)] * kSynthBvhScale;
    row[0] = p.x();
    row[1] = p.y();
    row[2] = p.z();
    for (int j = 0; j < J; ++j) {
      const V3 e = euler_zxy(body.local[static_cast<size_t>(f) * J + j]) / kDeg;
      double* out = row + doc.joints[doc_index[j]].channel_offset + (j == 0 ? 3 : 0);
      out[0] = e.x();
      out[1] = e.y();
      out[2] = e.z();
    }
  }
  return doc;
}

}  // namespace mmrl::synth
