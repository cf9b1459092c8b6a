#pragma once
// The inspector's view of one search (a character's or a crowd member's last query): its k best
// candidates (shared/search/candidates.h) with their cost per feature block, and each candidate's pose
// on the root given (the ghosts). Shared by Character.inspect and Crowd.inspect.
#include <vector>

#include <emscripten/val.h>

#include "shared/db/database.h"

namespace mmrl::wasm {

// Sets query, candidates [{frame, cost, blocks}] and ghosts (k * joints * 12) on `out`.
// Throws std::invalid_argument unless 1 <= k <= 64.
void set_inspection(emscripten::val& out, const Database& db, const std::vector<Vec3>& rest, const float* query27,
                    int k, int min_gap, const Quat& root_rotation, const Vec3& root_position);

// The 7 block costs as an owned Float32Array.
emscripten::val block_costs_of(const float* query27, const float* feature27);

}  // namespace mmrl::wasm
