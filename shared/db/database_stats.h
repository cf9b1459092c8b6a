#pragma once
// Summary figures of a database (what `mmrl db info` prints and the real-data tests check).
#include <array>
#include <string>
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

struct FeatureBlockStats {
  std::string name;
  float raw_min = 0, raw_max = 0, raw_mean = 0;  // over every dim of the block, raw (denormalized) values
};

struct DatabaseStats {
  int frames = 0, clips = 0, joints = 0, searchable = 0;
  size_t bytes = 0;
  double bytes_per_frame = 0;
  std::vector<FeatureBlockStats> blocks;   // feature::kBlocks order
  double contact_ratio[2] = {0, 0};        // fraction of frames with the left / right foot down
  // Foot skating: mean horizontal speed of a foot while it is labelled in contact. The foot's
  // speed is that of its slower contact point (ankle or toe): the planted one.
  double contact_foot_speed = 0;           // m/s
  double contact_foot_cm_per_frame = 0;    // same, cm per database frame
  int contact_samples = 0;
};

DatabaseStats compute_database_stats(const Database& db);

// Per-frame world horizontal speed (m/s) of a foot's planted point, inside clip ranges (side 0 = left).
std::vector<float> foot_contact_point_speeds(const Database& db, int side);

// Heading change (radians, +left) of the root over a clip, unwrapped frame to frame.
float clip_heading_change(const Database& db, int clip);
// Mean horizontal root speed (m/s) over a clip.
float clip_mean_speed(const Database& db, int clip);

}  // namespace mmrl
