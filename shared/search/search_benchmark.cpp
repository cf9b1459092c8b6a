#include "shared/search/search_benchmark.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "shared/anim/rng.h"

namespace mmrl {
namespace {

using Clock = std::chrono::steady_clock;
double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

}  // namespace

void realistic_query(const Database& db, std::mt19937_64& g, float* q27, float noise) {
  if (db.frames <= 0) throw std::invalid_argument("realistic_query: empty database");
  const int a = rng::index(g, db.frames), b = rng::index(g, db.frames);
  rng::Normal normal;
  for (int d = 0; d < feature::kDims; ++d)
    q27[d] = d < feature::kTrajectoryBegin ? db.feature(a)[d] : db.feature(b)[d] + noise * normal(g);
}

std::vector<float> realistic_queries(const Database& db, int n, uint64_t seed, float noise) {
  if (n <= 0) throw std::invalid_argument("realistic_queries: n must be positive");
  std::mt19937_64 g(seed);
  std::vector<float> q(static_cast<size_t>(n) * feature::kDims);
  for (int i = 0; i < n; ++i) realistic_query(db, g, &q[static_cast<size_t>(i) * feature::kDims], noise);
  return q;
}

Database replicate_features(const Database& base, int frames, float noise, uint64_t seed) {
  if (base.frames <= 0) throw std::invalid_argument("replicate_features: empty base database");
  if (frames <= 0) throw std::invalid_argument("replicate_features: frames must be positive");
  std::mt19937_64 g(seed);
  rng::Normal normal;
  Database db;
  db.fps = base.fps;
  db.frames = frames;
  db.features.resize(static_cast<size_t>(frames) * feature::kDims);
  db.searchable.resize(frames);
  for (int f = 0, copy = 0; f < frames; ++copy) {
    // Each copy is the whole base with its own small constant offset per dim and per clip
    // (a similar but not identical take), so copies do not collapse onto each other.
    int n = std::min(base.frames, frames - f);
    std::vector<float> shift(feature::kDims);
    for (auto& s : shift) s = copy == 0 ? 0.0f : noise * normal(g);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < feature::kDims; ++d)
        db.features[static_cast<size_t>(f + i) * feature::kDims + d] = base.feature(i)[d] + shift[d];
      db.searchable[f + i] = base.searchable[i];
    }
    for (size_t c = 0; c < base.range_starts.size() && base.range_starts[c] < n; ++c) {
      db.range_starts.push_back(f + base.range_starts[c]);
      db.range_stops.push_back(f + std::min(base.range_stops[c], n));
      db.clip_names.push_back(c < base.clip_names.size() ? base.clip_names[c] : "clip");
    }
    f += n;
  }
  return db;
}

SearchTiming time_search(const Database& db, const SearchIndex& index, const std::vector<float>& queries) {
  SearchTiming t;
  t.queries = static_cast<int>(queries.size() / feature::kDims);
  if (t.queries <= 0) throw std::invalid_argument("time_search: no queries");
  std::vector<SearchResult> ref(t.queries), got(t.queries);
  auto t0 = Clock::now();
  for (int i = 0; i < t.queries; ++i) ref[i] = search_brute_force(db, &queries[static_cast<size_t>(i) * feature::kDims]);
  t.brute_us = micros(Clock::now() - t0) / t.queries;
  t0 = Clock::now();
  for (int i = 0; i < t.queries; ++i) got[i] = index.search(&queries[static_cast<size_t>(i) * feature::kDims]);
  t.index_us = micros(Clock::now() - t0) / t.queries;
  for (int i = 0; i < t.queries; ++i)
    if (std::abs(got[i].cost - ref[i].cost) > 1e-5f) ++t.mismatches;
  t0 = Clock::now();
  index.search_batch(queries.data(), t.queries, got.data());
  t.batch_us = micros(Clock::now() - t0) / t.queries;
  for (int i = 0; i < t.queries; ++i)
    if (std::abs(got[i].cost - ref[i].cost) > 1e-5f) ++t.mismatches;
  return t;
}

SearchBenchmark run_search_benchmark(const Database& db, int queries, uint64_t seed) {
  SearchBenchmark b;
  b.frames = db.frames;
  const auto t0 = Clock::now();
  SearchIndex index(db);
  b.build_ms = micros(Clock::now() - t0) / 1000.0;
  b.index_bytes = index.bytes();
  b.searchable = index.size();
  b.timing = time_search(db, index, realistic_queries(db, queries, seed));
  return b;
}

}  // namespace mmrl
