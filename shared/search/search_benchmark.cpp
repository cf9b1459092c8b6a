#include "shared/search/search_benchmark.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mmrl {

void realistic_query(const Database& db, std::mt19937_64& rng, float* q27, float noise) {
  if (db.frames <= 0) throw std::invalid_argument("realistic_query: empty database");
  std::normal_distribution<float> normal(0.0f, noise);
  int a = static_cast<int>(rng() % db.frames), b = static_cast<int>(rng() % db.frames);
  for (int d = 0; d < feature::kDims; ++d)
    q27[d] = d < feature::kTrajectoryBegin ? db.feature(a)[d] : db.feature(b)[d] + normal(rng);
}

Database replicate_features(const Database& base, int frames, float noise, uint64_t seed) {
  if (base.frames <= 0) throw std::invalid_argument("replicate_features: empty base database");
  if (frames <= 0) throw std::invalid_argument("replicate_features: frames must be positive");
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, noise);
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
    for (auto& s : shift) s = copy == 0 ? 0.0f : normal(rng);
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

SearchBenchmark run_search_benchmark(const Database& db, int queries, uint64_t seed) {
  using clock = std::chrono::steady_clock;
  auto us = [](clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); };
  if (queries <= 0) throw std::invalid_argument("bench search: queries must be positive");
  SearchBenchmark b;
  b.frames = db.frames;
  b.queries = queries;
  auto t0 = clock::now();
  SearchIndex index(db);
  b.build_ms = us(clock::now() - t0) / 1000.0;
  b.index_bytes = index.bytes();
  b.searchable = index.size();

  std::mt19937_64 rng(seed);
  std::vector<float> qs(static_cast<size_t>(queries) * feature::kDims);
  for (int i = 0; i < queries; ++i) realistic_query(db, rng, &qs[static_cast<size_t>(i) * feature::kDims]);

  std::vector<SearchResult> ref(queries), got(queries);
  t0 = clock::now();
  for (int i = 0; i < queries; ++i) ref[i] = search_brute_force(db, &qs[static_cast<size_t>(i) * feature::kDims]);
  b.brute_us = us(clock::now() - t0) / queries;
  t0 = clock::now();
  for (int i = 0; i < queries; ++i) got[i] = index.search(&qs[static_cast<size_t>(i) * feature::kDims]);
  b.index_us = us(clock::now() - t0) / queries;
  t0 = clock::now();
  index.search_batch(qs.data(), queries, got.data());
  b.batch_us = us(clock::now() - t0) / queries;
  for (int i = 0; i < queries; ++i)
    if (std::abs(got[i].cost - ref[i].cost) > 1e-5f) ++b.mismatches;
  return b;
}

}  // namespace mmrl
