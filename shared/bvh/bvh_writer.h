#pragma once
#include <string>

#include "shared/anim/skeleton.h"
#include "shared/bvh/bvh_document.h"

namespace mmrl {

// Serializes a document so that parse_bvh(write_bvh(d)) == d (to printed precision).
std::string write_bvh(const BvhDocument& doc);
void save_bvh_file(const std::string& path, const BvhDocument& doc);

// A document for a clip on a skeleton (what the synthesizer and exporters write). Translations are
// multiplied by `units_per_metre` (1 = metres, 100 = centimetres). The root gets
// "Xposition Yposition Zposition Zrotation Xrotation Yrotation"; other joints "Zrotation Xrotation Yrotation",
// plus position channels when their local position leaves the offset in some frame. Leaves get no End Site.
BvhDocument make_bvh_document(const Skeleton& skeleton, const Clip& clip, double units_per_metre = 1.0);

}  // namespace mmrl
