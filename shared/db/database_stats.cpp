#include "shared/db/database_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shared/anim/quat.h"
#include "shared/db/contacts.h"
#include "shared/db/database_pose.h"

namespace mmrl {

std::vector<float> foot_contact_point_speeds(const Database& db, int side) {
  const int J = db.joints();
  const int foot = side == 0 ? db.roles.left_foot : db.roles.right_foot;
  const int toe = side == 0 ? db.roles.left_toe : db.roles.right_toe;
  std::vector<float> out(db.frames, 0.0f);
  std::vector<Vec3> P(J);
  std::vector<Quat> R(J);
  for (size_t c = 0; c < db.clip_names.size(); ++c) {
    const int a = db.range_starts[c], b = db.range_stops[c];
    std::vector<Vec3> fp, tp;
    for (int f = a; f < b; ++f) {
      database_global_pose(db, f, false, P.data(), R.data());
      fp.push_back(P[foot]);
      if (toe >= 0) tp.push_back(P[toe]);
    }
    std::vector<float> sf = series_speeds(fp, db.fps, true);
    std::vector<float> st = toe >= 0 ? series_speeds(tp, db.fps, true) : sf;
    for (int f = a; f < b; ++f) out[f] = std::min(sf[f - a], st[f - a]);
  }
  return out;
}

DatabaseStats compute_database_stats(const Database& db) {
  DatabaseStats s;
  s.frames = db.frames;
  s.clips = static_cast<int>(db.clip_names.size());
  s.joints = db.joints();
  for (uint8_t v : db.searchable) s.searchable += v;
  s.bytes = db.bytes();
  s.bytes_per_frame = db.frames ? static_cast<double>(s.bytes) / db.frames : 0.0;

  std::vector<float> raw(feature::kDims);
  std::array<double, 7> sum{};
  for (const auto& b : feature::kBlocks)
    s.blocks.push_back({b.name, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 0});
  for (int f = 0; f < db.frames; ++f) {
    std::copy(db.feature(f), db.feature(f) + feature::kDims, raw.begin());
    denormalize_features(db, raw.data());
    for (int b = 0; b < 7; ++b)
      for (int d = feature::kBlocks[b].begin; d < feature::kBlocks[b].begin + feature::kBlocks[b].dims; ++d) {
        s.blocks[b].raw_min = std::min(s.blocks[b].raw_min, raw[d]);
        s.blocks[b].raw_max = std::max(s.blocks[b].raw_max, raw[d]);
        sum[b] += raw[d];
      }
  }
  for (int b = 0; b < 7; ++b)
    s.blocks[b].raw_mean = db.frames ? static_cast<float>(sum[b] / (double(db.frames) * feature::kBlocks[b].dims)) : 0;

  double speed_sum = 0;
  for (int side = 0; side < 2; ++side) {
    std::vector<float> v = foot_contact_point_speeds(db, side);
    int on = 0;
    for (int f = 0; f < db.frames; ++f)
      if (db.contacts[f][side]) ++on, speed_sum += v[f];
    s.contact_ratio[side] = db.frames ? double(on) / db.frames : 0.0;
    s.contact_samples += on;
  }
  s.contact_foot_speed = s.contact_samples ? speed_sum / s.contact_samples : 0.0;
  s.contact_foot_cm_per_frame = s.contact_foot_speed * 100.0 / db.fps;
  return s;
}

float clip_heading_change(const Database& db, int clip) {
  constexpr double kPi = 3.14159265358979323846;  // M_PI is not standard C++ (WASM builds)
  const int a = db.range_starts.at(clip), b = db.range_stops.at(clip);
  double total = 0;
  for (int f = a + 1; f < b; ++f) {
    double d = heading_of(db.root_rotations[f]) - heading_of(db.root_rotations[f - 1]);
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    total += d;
  }
  return static_cast<float>(total);
}

float clip_mean_speed(const Database& db, int clip) {
  const int a = db.range_starts.at(clip), b = db.range_stops.at(clip);
  if (b - a < 2) return 0.0f;
  double len = 0;
  for (int f = a + 1; f < b; ++f) {
    Vec3 d = db.root_positions[f] - db.root_positions[f - 1];
    len += std::hypot(d.x(), d.z());
  }
  return static_cast<float>(len * db.fps / (b - a - 1));
}

}  // namespace mmrl
