#include "shared/bvh/bvh_edit.h"

#include <algorithm>

namespace mmrl {

BvhDocument bvh_drop_joints(const BvhDocument& doc, const std::vector<std::string>& names) {
  const int J = static_cast<int>(doc.joints.size());
  std::vector<char> drop(J, 0);
  for (const std::string& n : names) {
    auto it = std::find_if(doc.joints.begin(), doc.joints.end(), [&](const BvhJoint& b) { return b.name == n && !b.end_site; });
    if (it == doc.joints.end()) throw BvhError("drop joints: no joint named '" + n + "'");
    if (it->parent < 0) throw BvhError("drop joints: '" + n + "' is the root");
    drop[it - doc.joints.begin()] = 1;
  }
  for (int j = 0; j < J; ++j)
    if (doc.joints[j].parent >= 0 && drop[doc.joints[j].parent]) drop[j] = 1;  // parents come first

  BvhDocument out;
  out.frames = doc.frames;
  out.frame_time = doc.frame_time;
  std::vector<int> index(J, -1), columns;
  std::vector<char> has_child(J, 0), got_tip(J, 0);
  for (int j = 0; j < J; ++j)
    if (!drop[j] && doc.joints[j].parent >= 0) has_child[doc.joints[j].parent] = 1;
  for (int j = 0; j < J; ++j) {
    const BvhJoint& b = doc.joints[j];
    const int p = b.parent;
    if (drop[j]) {
      // The first removed child of a parent that keeps no child becomes its End Site.
      if (p >= 0 && !drop[p] && !has_child[p] && !got_tip[p]) {
        BvhJoint tip;
        tip.name = doc.joints[p].name + "_End";
        tip.parent = index[p];
        tip.offset = b.offset;
        // A zero-length child (CMU's LeftFingerBase) says nothing of the limb's end: follow its first children.
        for (int c = j; tip.offset.norm() < 1e-9;) {
          int next = -1;
          for (int k = c + 1; k < J && next < 0; ++k)
            if (doc.joints[k].parent == c) next = k;
          if (next < 0) break;
          tip.offset += doc.joints[next].offset;
          c = next;
        }
        tip.end_site = true;
        tip.channel_offset = out.channel_count;
        out.joints.push_back(tip);
        got_tip[p] = 1;
      }
      continue;
    }
    BvhJoint k = b;
    k.parent = p < 0 ? -1 : index[p];
    k.channel_offset = out.channel_count;
    for (size_t c = 0; c < b.channels.size(); ++c) columns.push_back(b.channel_offset + static_cast<int>(c));
    out.channel_count += static_cast<int>(b.channels.size());
    index[j] = static_cast<int>(out.joints.size());
    out.joints.push_back(k);
  }
  out.data.reserve(static_cast<size_t>(out.frames) * out.channel_count);
  for (int f = 0; f < doc.frames; ++f)
    for (int c : columns) out.data.push_back(doc.value(f, c));
  return out;
}

BvhDocument bvh_keep_every(const BvhDocument& doc, int k) {
  if (k < 1) throw BvhError("keep every: k must be >= 1, got " + std::to_string(k));
  BvhDocument out = doc;
  out.frames = (doc.frames + k - 1) / k;
  out.frame_time = doc.frame_time * k;
  out.data.clear();
  out.data.reserve(static_cast<size_t>(out.frames) * doc.channel_count);
  for (int f = 0; f < doc.frames; f += k)
    out.data.insert(out.data.end(), doc.data.begin() + static_cast<size_t>(f) * doc.channel_count,
                    doc.data.begin() + static_cast<size_t>(f + 1) * doc.channel_count);
  return out;
}

}  // namespace mmrl
