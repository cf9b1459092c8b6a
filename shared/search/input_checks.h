#pragma once
// Input checks shared by the brute-force and indexed searches: bad input throws, never crashes.
#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/db/database.h"

namespace mmrl::search_detail {

inline void check_query(const float* q27) {
  if (!q27) throw std::invalid_argument("search: null query");
  for (int d = 0; d < feature::kDims; ++d)
    if (!std::isfinite(q27[d]))
      throw std::invalid_argument("search: query dimension " + std::to_string(d) + " is not finite");
}

inline void check_database(const Database& db) {
  const size_t n = static_cast<size_t>(db.frames);
  if (db.frames < 0 || db.features.size() != n * feature::kDims)
    throw std::invalid_argument("search: database has " + std::to_string(db.features.size()) +
                                " feature values for " + std::to_string(db.frames) + " frames (need 27 each)");
  if (db.searchable.size() != n)
    throw std::invalid_argument("search: database searchable flags (" + std::to_string(db.searchable.size()) +
                                ") do not match its " + std::to_string(db.frames) + " frames");
}

}  // namespace mmrl::search_detail
