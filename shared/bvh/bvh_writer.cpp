#include "shared/bvh/bvh_writer.h"

#include <cstdio>
#include <stdexcept>

#include "shared/io/atomic_file.h"

namespace mmrl {

namespace {

// 9 significant digits: every float survives the trip exactly, doubles to ~1e-9 relative.
void put_number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  out += buf;
}

void put_offset(std::string& out, const std::string& indent, const Eigen::Vector3d& o) {
  out += indent + "OFFSET";
  for (int k = 0; k < 3; ++k) {
    out += ' ';
    put_number(out, o[k]);
  }
  out += '\n';
}

struct Writer {
  const BvhDocument& doc;
  std::vector<std::vector<int>> children;
  std::vector<int> order;  // joints in written (depth-first) order, for the frame rows
  std::string out;

  void joint(int j, int depth) {
    const BvhJoint& b = doc.joints[j];
    const std::string indent(depth, '\t');
    if (b.end_site) {
      out += indent + "End Site\n" + indent + "{\n";
      put_offset(out, indent + "\t", b.offset);
      out += indent + "}\n";
      return;
    }
    order.push_back(j);
    out += indent + (b.parent < 0 ? "ROOT " : "JOINT ") + b.name + "\n" + indent + "{\n";
    put_offset(out, indent + "\t", b.offset);
    out += indent + "\tCHANNELS " + std::to_string(b.channels.size());
    for (BvhChannel c : b.channels) out += std::string(" ") + bvh_channel_name(c);
    out += '\n';
    for (int c : children[j]) joint(c, depth + 1);
    out += indent + "}\n";
  }
};

}  // namespace

std::string write_bvh(const BvhDocument& doc) {
  const int J = static_cast<int>(doc.joints.size());
  if (J == 0) throw std::runtime_error("write_bvh: document has no joints");
  if (doc.frames < 0 || doc.data.size() != static_cast<size_t>(doc.frames) * doc.channel_count)
    throw std::runtime_error("write_bvh: data holds " + std::to_string(doc.data.size()) + " values, expected " +
                             std::to_string(doc.frames) + " frames x " + std::to_string(doc.channel_count) +
                             " channels");
  if (!(doc.frame_time > 0.0)) throw std::runtime_error("write_bvh: frame time must be positive");
  Writer w{doc, std::vector<std::vector<int>>(J), {}, {}};
  std::vector<int> roots;
  for (int j = 0; j < J; ++j) {
    const BvhJoint& b = doc.joints[j];
    if (b.parent >= j) throw std::runtime_error("write_bvh: joint '" + b.name + "' comes before its parent");
    if (b.parent < 0 && b.end_site) throw std::runtime_error("write_bvh: End Site '" + b.name + "' has no parent");
    if (!b.end_site && b.channel_offset + static_cast<int>(b.channels.size()) > doc.channel_count)
      throw std::runtime_error("write_bvh: channels of '" + b.name + "' lie outside the frame row");
    if (b.parent < 0) roots.push_back(j);
    else w.children[b.parent].push_back(j);
  }
  w.out = "HIERARCHY\n";
  for (int r : roots) w.joint(r, 0);
  char buf[64];
  std::snprintf(buf, sizeof buf, "MOTION\nFrames: %d\nFrame Time: %.9g\n", doc.frames, doc.frame_time);
  w.out += buf;
  // Rows follow the written joint order, which equals doc order for parsed (depth-first) documents.
  for (int f = 0; f < doc.frames; ++f) {
    bool first = true;
    for (int j : w.order) {
      const BvhJoint& b = doc.joints[j];
      for (size_t c = 0; c < b.channels.size(); ++c) {
        if (!first) w.out += ' ';
        first = false;
        put_number(w.out, doc.value(f, b.channel_offset + static_cast<int>(c)));
      }
    }
    w.out += '\n';
  }
  return w.out;
}

void save_bvh_file(const std::string& path, const BvhDocument& doc) {
  io::write_file_atomic(path, write_bvh(doc));
}

}  // namespace mmrl
