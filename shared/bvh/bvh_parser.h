#pragma once
#include <string>
#include <string_view>

#include "shared/bvh/bvh_document.h"

namespace mmrl {

// Parses BVH text. Accepts any channel count/order per joint, End Site, CRLF, tabs,
// exponent notation, and frame rows wrapped over several lines. Throws BvhError
// naming `source_name`, the line and what was expected.
BvhDocument parse_bvh(std::string_view text, const std::string& source_name = "<memory>");
BvhDocument load_bvh_file(const std::string& path);

}  // namespace mmrl
