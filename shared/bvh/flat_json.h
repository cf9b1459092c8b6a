#pragma once
// A parser for the one JSON shape the core reads: a flat object of string values
// ({"hips": "pelvis", ...}). Kept tiny and dependency-free so the core builds with Emscripten.
#include <string>
#include <utility>
#include <vector>

namespace mmrl {

// Throws std::runtime_error naming the character position and what was expected.
std::vector<std::pair<std::string, std::string>> parse_flat_json_object(const std::string& text);

}  // namespace mmrl
