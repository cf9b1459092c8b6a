#include "shared/db/source_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "shared/anim/quat.h"
#include "shared/db/contacts.h"
#include "shared/db/database_pose.h"
#include "shared/db/database_stats.h"

namespace mmrl {

namespace {

constexpr double kPi = 3.14159265358979323846;

template <size_t N>
int bin_of(const std::array<float, N>& edges, double v) {
  int b = 0;
  while (b + 1 < static_cast<int>(N) && v >= edges[b + 1]) ++b;
  return b;
}

double ground_speed(const Vec3& v) { return std::hypot(v.x(), v.z()); }

}  // namespace

std::vector<SourceStats> compute_source_stats(const Database& db) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<int>> clips;
  for (size_t c = 0; c < db.clip_names.size(); ++c) {
    const std::string s = c < db.provenance.size() ? db.provenance[c].source : std::string("all");
    if (!clips.count(s)) order.push_back(s);
    clips[s].push_back(static_cast<int>(c));
  }
  const std::vector<float> skate[2] = {foot_contact_point_speeds(db, 0), foot_contact_point_speeds(db, 1)};
  const int ahead = feature::kTrajectoryOffsets[2];
  std::vector<SourceStats> out;
  for (const std::string& name : order) {
    SourceStats s;
    s.source = name;
    int on[2] = {0, 0}, searchable = 0;
    double skate_sum = 0, speed_sum = 0;
    for (int c : clips[name]) {
      ++s.clips;
      for (int f = db.range_starts[c]; f < db.range_stops[c]; ++f) {
        ++s.frames;
        for (int side = 0; side < 2; ++side)
          if (db.contacts[f][side]) ++on[side], skate_sum += skate[side][f];
        const double v = ground_speed(db.root_velocities[f]);
        speed_sum += v;
        s.max_speed = std::max(s.max_speed, v);
        s.speed_share[bin_of(kSpeedBins, v)] += 1;
        if (!db.searchable[f]) continue;
        ++searchable;
        const Vec3 d = db.root_rotations[f].conjugate() * (db.root_rotations[f + ahead] * Vec3::UnitZ());
        const double deg = std::atan2(d.x(), d.z()) * 180.0 / kPi;  // + = to the left (+X)
        (deg >= 0 ? s.turn_left : s.turn_right)[bin_of(kTurnBins, std::abs(deg))] += 1;
      }
    }
    if (s.frames == 0) continue;
    for (int side = 0; side < 2; ++side) s.contact_ratio[side] = double(on[side]) / s.frames;
    s.contact_foot_speed = on[0] + on[1] ? skate_sum / (on[0] + on[1]) : 0.0;
    s.contact_foot_cm_per_frame = s.contact_foot_speed * 100.0 / db.fps;
    s.mean_speed = speed_sum / s.frames;
    for (double& x : s.speed_share) x /= s.frames;
    for (int b = 0; b < static_cast<int>(kTurnBins.size()) && searchable; ++b)
      s.turn_left[b] /= searchable, s.turn_right[b] /= searchable;
    out.push_back(s);
  }
  return out;
}

ClipCheck check_clip(const Database& db, int clip) {
  ClipCheck k;
  const int a = db.range_starts.at(clip), b = db.range_stops.at(clip), n = b - a;
  const int J = db.joints();
  std::vector<Vec3> P(J), feet[2];
  std::vector<Quat> R(J);
  int on[2] = {0, 0};
  double speed_sum = 0;
  for (int f = a; f < b; ++f) {
    for (int side = 0; side < 2; ++side) on[side] += db.contacts[f][side];
    const double v = ground_speed(db.root_velocities[f]);
    speed_sum += v;
    k.peak_root_speed = std::max(k.peak_root_speed, v);
    database_global_pose(db, f, false, P.data(), R.data());
    feet[0].push_back(P[db.roles.left_foot]);
    feet[1].push_back(P[db.roles.right_foot]);
  }
  for (int side = 0; side < 2; ++side) {
    k.contact_ratio[side] = double(on[side]) / n;
    for (float v : series_speeds(feet[side], db.fps)) k.peak_foot_speed = std::max(k.peak_foot_speed, double(v));
  }
  k.mean_speed = speed_sum / n;
  char buf[200];
  if (k.peak_root_speed > kPlausibleRootSpeed || k.peak_foot_speed > kPlausibleFootSpeed) {
    std::snprintf(buf, sizeof buf, "faster than a person: root %.1f m/s, feet %.1f m/s", k.peak_root_speed,
                  k.peak_foot_speed);
    k.problems.push_back(buf);
  }
  // A walking person has each foot down 55-65% of the time, a runner 20-40% (a sprinter less; captures at
  // 30 fps see short stances as fewer frames), someone standing ~100%.
  const double lo = std::min(k.contact_ratio[0], k.contact_ratio[1]), hi = std::max(k.contact_ratio[0], k.contact_ratio[1]);
  const bool moving = k.mean_speed > 0.5, running = k.mean_speed > 2.5;
  if ((moving && (lo < (running ? 0.08 : 0.15) || hi > 0.95)) || (!moving && hi < 0.4) || hi - lo > 0.35) {
    std::snprintf(buf, sizeof buf,
                  "contacts unlike a %s person's: left %.0f%%, right %.0f%% of frames (check its ground and feet)",
                  running ? "running" : moving ? "walking" : "standing", 100 * k.contact_ratio[0], 100 * k.contact_ratio[1]);
    k.problems.push_back(buf);
  }
  return k;
}

}  // namespace mmrl
