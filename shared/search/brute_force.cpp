#include "shared/search/input_checks.h"
#include "shared/search/search.h"

namespace mmrl {

SearchResult search_brute_force(const Database& db, const float* query27) {
  return search_brute_force(db, query27, FrameExclusion{});
}

SearchResult search_brute_force(const Database& db, const float* query27, FrameExclusion exclude) {
  search_detail::check_database(db);
  search_detail::check_query(query27);
  SearchResult best;
  // Four frames at a time: independent sums keep the CPU busy, while each frame's cost is still
  // summed in dimension order (bit-identical to feature_cost).
  const int n4 = db.frames / 4 * 4;
  for (int f = 0; f < n4; f += 4) {
    const float* x = db.feature(f);
    float c[4] = {0, 0, 0, 0};
    for (int d = 0; d < feature::kDims; ++d)
      for (int k = 0; k < 4; ++k) {
        float t = x[k * feature::kDims + d] - query27[d];
        c[k] += t * t;
      }
    for (int k = 0; k < 4; ++k)
      if (db.searchable[f + k] && !exclude.contains(f + k) && c[k] < best.cost)
        best = {f + k, c[k]};  // strict: first of ties wins
  }
  for (int f = n4; f < db.frames; ++f) {
    if (!db.searchable[f] || exclude.contains(f)) continue;
    float c = feature_cost(db.feature(f), query27);
    if (c < best.cost) best = {f, c};
  }
  return best;
}

}  // namespace mmrl
