#pragma once
// Where a database's motion is at rest: the frames a character can stand on (the arrival's settle test,
// shared/quality/arrival_tracker.h, uses the same speed) and the clips that end standing (stop takes),
// whose unsearchable last second the matcher may still play into (Matcher::keepable).
#include <string>

#include "shared/db/database.h"

namespace mmrl {

constexpr float kRestSpeed = 0.2f;    // m/s: the root over the ground slower than this is at rest
constexpr float kRestYawRate = 0.5f;  // rad/s: a clip ending in a turn on the spot does not end at rest

bool frame_at_rest(const Database& db, int frame);
// Its last frame at rest and not turning: its trajectory features, clamped at that frame, then hold
// beyond the take (the person stays where it ended).
bool clip_ends_at_rest(const Database& db, int clip);

struct RestStats {
  int frames = 0, searchable = 0;  // frames at rest, and of them the searchable ones
  int longest = 0;                 // frames of the longest stretch at rest in one clip
  std::string longest_clip;
  int clips_ending = 0;                      // clips that end at rest
  double end_rest_min = 0, end_rest_max = 0; // s at rest at the end of those clips
};

RestStats compute_rest_stats(const Database& db);

}  // namespace mmrl
