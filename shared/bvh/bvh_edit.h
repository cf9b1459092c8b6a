#pragma once
// Editing a BVH document without converting it: the raw channel values stay as written, so an edited
// file still exercises the importer like the original (used to curate the shipped CMU set).
#include <string>
#include <vector>

#include "shared/bvh/bvh_document.h"

namespace mmrl {

// Removes the named joints and everything below them. A parent left without children ends in an End Site
// where the first removed child was (or, when that child
// has no length, where its first non-zero descendant along first children is). Throws BvhError naming a joint that is not in the document, or the root.
BvhDocument bvh_drop_joints(const BvhDocument& doc, const std::vector<std::string>& names);

// Keeps frames 0, k, 2k, ... (the frame time grows k times). k >= 1.
BvhDocument bvh_keep_every(const BvhDocument& doc, int k);

}  // namespace mmrl
