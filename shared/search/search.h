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

// Reference: scans every searchable frame.
SearchResult search_brute_force(const Database& db, const float* query27);

// Exact accelerated search: returns the same frame as brute force (up to ties).
class SearchIndex {
 public:
  SearchIndex() = default;
  explicit SearchIndex(const Database& db);

  SearchResult search(const float* query27) const;
  // Excludes nothing, but starts from a known candidate (e.g. the frame now playing) to prune early.
  SearchResult search(const float* query27, SearchResult initial) const;
  // Many queries at once (row-major n x 27); out has n entries.
  void search_batch(const float* queries, int n, SearchResult* out) const;

  const Database* database() const { return db_; }
  size_t bytes() const;

 private:
  const Database* db_ = nullptr;
  // implementation data (chosen by search.cpp) lives below
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace mmrl
