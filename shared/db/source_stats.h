#pragma once
// Figures per data source (the --bvh folder a clip came from) and per clip: what `mmrl db info` prints
// to compare sources built together with each built alone, and to find clips that are still wrong.
#include <array>
#include <string>
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

// Root speed bins (m/s, lower edges) and turning bins: the heading change the +60-frame trajectory
// direction shows (degrees, lower edges of |angle|), split left / right.
constexpr std::array<float, 7> kSpeedBins = {0.0f, 0.25f, 0.75f, 1.25f, 1.75f, 2.5f, 3.5f};
constexpr std::array<float, 5> kTurnBins = {0.0f, 15.0f, 45.0f, 90.0f, 135.0f};

struct SourceStats {
  std::string source;
  int clips = 0, frames = 0;
  double contact_ratio[2] = {0, 0};
  double contact_foot_speed = 0;  // m/s, mean over contact foot-frames (as DatabaseStats)
  double contact_foot_cm_per_frame = 0;
  double mean_speed = 0, max_speed = 0;       // root over the ground, m/s
  std::array<double, kSpeedBins.size()> speed_share{};  // share of frames per speed bin
  std::array<double, kTurnBins.size()> turn_left{}, turn_right{};  // share of searchable frames
};

// Groups clips by provenance source (one group "all" when the database has no provenance).
std::vector<SourceStats> compute_source_stats(const Database& db);

struct ClipCheck {
  double contact_ratio[2] = {0, 0};
  double mean_speed = 0;       // root, m/s
  double peak_root_speed = 0;  // m/s over the ground
  double peak_foot_speed = 0;  // m/s, world, either foot
  std::vector<std::string> problems;  // implausible speeds, contact ratios unlike a walking/running/standing person's
};

// Plausibility limits for what the database holds (m/s): a sprinter's root, a kicking foot.
constexpr double kPlausibleRootSpeed = 12.0, kPlausibleFootSpeed = 25.0;

ClipCheck check_clip(const Database& db, int clip);

}  // namespace mmrl
