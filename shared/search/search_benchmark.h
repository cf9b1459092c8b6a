#pragma once
// Search figures shared by `mmrl bench search`, `mmrl fixture --bench-out` and the wasm build's
// SearchIndex.searchTiming, so every build times the very same queries on the same database.
#include <cstdint>
#include <random>
#include <vector>

#include "shared/search/search.h"

namespace mmrl {

// What the RL policy sends: c of a random frame, t of another random frame plus Gaussian noise
// (portable draws: the same seed gives the same queries natively and in wasm).
void realistic_query(const Database& db, std::mt19937_64& rng, float* query27, float noise = 0.05f);
std::vector<float> realistic_queries(const Database& db, int n, uint64_t seed, float noise = 0.05f);  // n x 27

// A database with `frames` frames made from `base` by repeating its features with small noise
// (only features, searchable and clip ranges are filled: enough to benchmark the search).
Database replicate_features(const Database& base, int frames, float noise, uint64_t seed);

struct SearchTiming {
  int queries = 0;
  double brute_us = 0, index_us = 0, batch_us = 0;  // mean microseconds per query
  int mismatches = 0;  // queries where the index's cost differs from brute force's by > 1e-5
};
// Brute force, the index one query at a time, and the index's batch on `queries` (n x 27).
SearchTiming time_search(const Database& db, const SearchIndex& index, const std::vector<float>& queries);

struct SearchBenchmark {
  int frames = 0, searchable = 0;
  double build_ms = 0;
  size_t index_bytes = 0;
  SearchTiming timing;
};
// Builds the index on `db`, then times `queries` realistic queries drawn from `seed`.
SearchBenchmark run_search_benchmark(const Database& db, int queries, uint64_t seed);

}  // namespace mmrl
