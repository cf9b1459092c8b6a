#pragma once
// The clip [start, stop) holding a frame; the whole database when it has no clip ranges.
#include <algorithm>

#include "shared/db/database.h"

namespace mmrl {

struct FrameRange {
  int start = 0, stop = 0;
};

inline FrameRange clip_range_of(const Database& db, int frame) {
  if (db.range_starts.empty()) return {0, db.frames};
  auto it = std::upper_bound(db.range_starts.begin(), db.range_starts.end(), frame);
  size_t c = it == db.range_starts.begin() ? 0 : static_cast<size_t>(it - db.range_starts.begin()) - 1;
  return {db.range_starts[c], db.range_stops[c]};
}

}  // namespace mmrl
