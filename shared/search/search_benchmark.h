#pragma once
// Figures for `mmrl bench search`: brute force vs the index on realistic queries.
#include <cstdint>
#include <random>

#include "shared/search/search.h"

namespace mmrl {

// What the RL policy sends: c of a random frame, t of another random frame plus Gaussian noise.
void realistic_query(const Database& db, std::mt19937_64& rng, float* query27, float noise = 0.05f);

// A database with `frames` frames made from `base` by repeating its features with small noise
// (only features, searchable and clip ranges are filled: enough to benchmark the search).
Database replicate_features(const Database& base, int frames, float noise, uint64_t seed);

struct SearchBenchmark {
  int frames = 0, searchable = 0, queries = 0;
  double brute_us = 0, index_us = 0, batch_us = 0;  // per query
  double build_ms = 0;
  size_t index_bytes = 0;
  int mismatches = 0;  // queries where the index's cost differs from brute force's by > 1e-5
};

SearchBenchmark run_search_benchmark(const Database& db, int queries, uint64_t seed);

}  // namespace mmrl
