#include "shared/search/candidates.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include "shared/search/input_checks.h"

namespace mmrl {

BlockCosts block_costs(const float* q, const float* x) {
  BlockCosts out{};
  for (int b = 0; b < 7; ++b) {
    const feature::Block& block = feature::kBlocks[b];
    float c = 0.0f;
    for (int d = block.begin; d < block.begin + block.dims; ++d) c += (x[d] - q[d]) * (x[d] - q[d]);
    out[b] = c;
  }
  return out;
}

std::vector<Candidate> best_candidates(const Database& db, const float* q, int k, int min_gap) {
  search_detail::check_database(db);
  search_detail::check_query(q);
  if (k < 1) throw std::invalid_argument("best_candidates: k must be >= 1");
  min_gap = std::max(0, min_gap);
  std::vector<int> frames;
  std::vector<float> cost(db.frames);
  for (int f = 0; f < db.frames; ++f)
    if (db.searchable[f]) frames.push_back(f), cost[f] = feature_cost(db.feature(f), q);
  // Each pick rules out at most 2 * min_gap others, so the k picks lie among the k * (2 * min_gap + 1) cheapest.
  const size_t pool = std::min(frames.size(), static_cast<size_t>(k) * (2 * min_gap + 1));
  auto cheaper = [&](int a, int b) { return cost[a] < cost[b] || (cost[a] == cost[b] && a < b); };
  std::partial_sort(frames.begin(), frames.begin() + pool, frames.end(), cheaper);
  std::vector<Candidate> out;
  for (size_t i = 0; i < pool && static_cast<int>(out.size()) < k; ++i) {
    const int f = frames[i];
    const bool near = std::any_of(out.begin(), out.end(), [&](const Candidate& c) {
      return min_gap > 0 && db.clip_of(c.frame) == db.clip_of(f) && std::abs(c.frame - f) < min_gap;
    });
    if (!near) out.push_back({f, cost[f], block_costs(q, db.feature(f))});
  }
  return out;
}

}  // namespace mmrl
