#pragma once
// Search timing shared by the wasm build (SearchIndex.searchTiming) and the native
// `mmrl fixture --bench-out`, so both time the very same queries on the same database.
// Queries are database features with the trajectory part moved, as the policy does;
// the noise comes from an integer hash (not std distributions, which differ between
// libstdc++ and libc++).
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "shared/db/database.h"
#include "shared/search/search.h"

namespace mmrl {

inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline float hash_uniform(uint64_t& state) {  // [-1, 1)
  return static_cast<float>(splitmix64(state) >> 40) / static_cast<float>(1ull << 23) - 1.0f;
}

// n x 27, row-major.
inline std::vector<float> make_timing_queries(const Database& db, int n, uint64_t seed, float noise = 0.5f) {
  if (db.frames <= 0) throw std::invalid_argument("timing queries: empty database");
  if (n <= 0) throw std::invalid_argument("timing queries: n must be positive");
  std::vector<float> q(static_cast<size_t>(n) * feature::kDims);
  uint64_t state = seed;
  for (int i = 0; i < n; ++i) {
    const int f = static_cast<int>(splitmix64(state) % static_cast<uint64_t>(db.frames));
    float* row = &q[static_cast<size_t>(i) * feature::kDims];
    for (int d = 0; d < feature::kDims; ++d) row[d] = db.feature(f)[d];
    for (int d = feature::kTrajectoryBegin; d < feature::kDims; ++d) row[d] += noise * hash_uniform(state);
  }
  return q;
}

struct SearchTiming {
  int queries = 0;
  double us_brute = 0.0, us_index = 0.0;  // mean microseconds per query
  int mismatches = 0;                     // index frame != brute frame with a different cost (should be 0)
};

inline SearchTiming time_search(const Database& db, const SearchIndex& index, const std::vector<float>& queries) {
  using clock = std::chrono::steady_clock;
  SearchTiming t;
  t.queries = static_cast<int>(queries.size() / feature::kDims);
  std::vector<SearchResult> brute(t.queries), fast(t.queries);
  auto t0 = clock::now();
  for (int i = 0; i < t.queries; ++i) brute[i] = search_brute_force(db, &queries[static_cast<size_t>(i) * feature::kDims]);
  auto t1 = clock::now();
  for (int i = 0; i < t.queries; ++i) fast[i] = index.search(&queries[static_cast<size_t>(i) * feature::kDims]);
  auto t2 = clock::now();
  for (int i = 0; i < t.queries; ++i)
    if (brute[i].frame != fast[i].frame && brute[i].cost != fast[i].cost) ++t.mismatches;
  t.us_brute = std::chrono::duration<double, std::micro>(t1 - t0).count() / t.queries;
  t.us_index = std::chrono::duration<double, std::micro>(t2 - t1).count() / t.queries;
  return t;
}

}  // namespace mmrl
