#pragma once
#include <string>

#include "shared/bvh/bvh_document.h"

namespace mmrl {

// Serializes a document so that parse_bvh(write_bvh(d)) == d (to printed precision).
std::string write_bvh(const BvhDocument& doc);
void save_bvh_file(const std::string& path, const BvhDocument& doc);

}  // namespace mmrl
