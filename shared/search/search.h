#pragma once
// Nearest-neighbour search over the database's normalized 27-d features (squared L2),
// restricted to searchable frames.
#include <limits>
#include <memory>
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

struct SearchResult {
  int frame = -1;
  float cost = std::numeric_limits<float>::infinity();
};

// Frames [begin, end) a search must not return (the matcher's: those it has just played).
struct FrameExclusion {
  int begin = 0, end = 0;
  bool contains(int f) const { return f >= begin && f < end; }
};

// Reference: scans every searchable frame. Throws std::invalid_argument on a NaN/inf query.
SearchResult search_brute_force(const Database& db, const float* query27);
SearchResult search_brute_force(const Database& db, const float* query27, FrameExclusion exclude);

// Squared L2 over the 27 dims, summed in dimension order (the reference cost).
inline float feature_cost(const float* a27, const float* b27) {
  float c = 0.0f;
  for (int d = 0; d < feature::kDims; ++d) {
    float t = a27[d] - b27[d];
    c += t * t;
  }
  return c;
}

// Exact accelerated search: returns the same frame as brute force (up to ties).
class SearchIndex {
 public:
  SearchIndex() = default;
  explicit SearchIndex(const Database& db);

  SearchResult search(const float* query27) const;
  // Excludes nothing, but starts from a known candidate (e.g. the frame now playing) to prune early.
  SearchResult search(const float* query27, SearchResult initial) const;
  // Nor returns a frame of `exclude` (the initial candidate is the caller's to choose).
  SearchResult search(const float* query27, SearchResult initial, FrameExclusion exclude) const;
  // Many queries at once (row-major n x 27); out has n entries. threads > 1 splits the
  // queries over std::threads (results are identical; ignored where threads are unavailable).
  void search_batch(const float* queries, int n, SearchResult* out, int threads = 1) const;

  const Database* database() const { return db_; }
  int size() const;      // searchable frames indexed
  size_t bytes() const;  // memory held by the index (not the database)

 private:
  const Database* db_ = nullptr;
  // implementation data (chosen by search.cpp) lives below
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace mmrl
