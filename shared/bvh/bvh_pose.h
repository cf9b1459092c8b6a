#pragma once
// BVH channels -> local joint transforms, in file units and file axes (no unit, axis or rate handling).
#include <vector>

#include "shared/anim/skeleton.h"
#include "shared/bvh/bvh_document.h"

namespace mmrl {

// Rotation channels compose in the order listed: "Zrotation Xrotation Yrotation" -> Rz * Rx * Ry (degrees).
Quat bvh_rotation(const std::vector<BvhChannel>& channels, const double* values);

// Skeleton without End Sites (offsets in file units) and, for each kept joint, its index in doc.joints.
// End Sites listed in keep_end_sites (doc.joints indices) stay, as joints without channels (a foot that ends
// in an End Site keeps its tip as a contact point).
Skeleton bvh_skeleton(const BvhDocument& doc, std::vector<int>* doc_index = nullptr,
                      const std::vector<int>& keep_end_sites = {});

// Every frame's local pose at the file's rate and units. Position channels of any joint replace the
// matching offset component; joints without them sit at their offset.
Clip bvh_clip(const BvhDocument& doc, const Skeleton& skeleton, const std::vector<int>& doc_index);

// Checks the document's internal consistency (one root, parents first, channel layout, data size).
void validate_bvh(const BvhDocument& doc, const std::string& name);

}  // namespace mmrl
