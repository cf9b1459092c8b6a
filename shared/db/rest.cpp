#include "shared/db/rest.h"

#include <algorithm>
#include <cmath>

namespace mmrl {

bool frame_at_rest(const Database& db, int frame) {
  const Vec3& v = db.root_velocities[frame];
  return std::hypot(v.x(), v.z()) < kRestSpeed;
}

bool clip_ends_at_rest(const Database& db, int clip) {
  const int last = db.range_stops[clip] - 1;
  return frame_at_rest(db, last) && std::abs(db.root_angular_velocities[last].y()) < kRestYawRate;
}

RestStats compute_rest_stats(const Database& db) {
  RestStats s;
  bool first_end = true;
  for (int c = 0; c < static_cast<int>(db.range_starts.size()); ++c) {
    int run = 0;
    for (int f = db.range_starts[c]; f < db.range_stops[c]; ++f) {
      if (!frame_at_rest(db, f)) {
        run = 0;
        continue;
      }
      ++s.frames;
      s.searchable += db.searchable[f] != 0;
      if (++run > s.longest) s.longest = run, s.longest_clip = db.clip_names[c];
    }
    if (!clip_ends_at_rest(db, c)) continue;
    ++s.clips_ending;
    const double end = run / db.fps;  // the stretch still running at the clip's end
    s.end_rest_min = first_end ? end : std::min(s.end_rest_min, end);
    s.end_rest_max = first_end ? end : std::max(s.end_rest_max, end);
    first_end = false;
  }
  return s;
}

}  // namespace mmrl
