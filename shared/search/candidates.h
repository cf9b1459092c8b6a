#pragma once
// Why a frame was chosen: the cost of a candidate per feature block (what the inspector shows) and the best
// candidates of a query, the runner-ups kept apart so they are other moments, not the winner's neighbours.
#include <array>
#include <vector>

#include "shared/search/search.h"

namespace mmrl {

using BlockCosts = std::array<float, 7>;  // per feature::kBlocks; they sum to feature_cost

BlockCosts block_costs(const float* query27, const float* feature27);

struct Candidate {
  int frame = -1;
  float cost = 0.0f;
  BlockCosts blocks{};
};

// The k cheapest searchable frames for the query (exact, every frame scanned), cheapest first, no two of the
// same clip less than `min_gap` frames apart (0: plain k nearest). The first is brute force's best (ties
// aside). Throws std::invalid_argument on a NaN/inf query or k < 1.
std::vector<Candidate> best_candidates(const Database& db, const float* query27, int k, int min_gap);

}  // namespace mmrl
