#include <catch2/catch.hpp>

#include "shared/db/rest.h"

using namespace mmrl;

namespace {

// Three 120-frame clips at 60 fps: a walk that stops (its last 30 frames at rest), a steady walk,
// and a walk that ends turning on the spot. The last second of each is not searchable.
Database three_clips() {
  Database db;
  db.fps = 60.0f;
  db.frames = 360;
  db.root_velocities.assign(db.frames, Vec3(0, 0, 1.2f));
  db.root_angular_velocities.assign(db.frames, Vec3::Zero());
  db.searchable.assign(db.frames, 1);
  for (int c = 0; c < 3; ++c) {
    db.clip_names.push_back("clip" + std::to_string(c));
    db.range_starts.push_back(120 * c);
    db.range_stops.push_back(120 * c + 120);
    for (int f = 120 * c + 60; f < 120 * c + 120; ++f) db.searchable[f] = 0;
  }
  for (int f = 60; f < 120; ++f) db.root_velocities[f] = Vec3(0, 0, f < 90 ? 1.2f * (90 - f) / 30.0f : 0.05f);
  for (int f = 300; f < 360; ++f) db.root_velocities[f] = Vec3(0.05f, 0, 0), db.root_angular_velocities[f] = Vec3(0, 1.5f, 0);
  return db;
}

}  // namespace

TEST_CASE("rest: frames below the rest speed, clips that end at rest and not turning", "[db]") {
  const Database db = three_clips();
  CHECK_FALSE(frame_at_rest(db, 0));
  CHECK(frame_at_rest(db, 100));
  CHECK(frame_at_rest(db, 330));  // slow, though turning
  CHECK(clip_ends_at_rest(db, 0));
  CHECK_FALSE(clip_ends_at_rest(db, 1));
  CHECK_FALSE(clip_ends_at_rest(db, 2));  // a turn on the spot: its clamped facing would be wrong

  const RestStats s = compute_rest_stats(db);
  // clip 0: the speed falls below 0.2 m/s at frame 86 (1.2 * 4 / 30 = 0.16), so 34 frames; clip 2: 60.
  CHECK(s.frames == 34 + 60);
  CHECK(s.searchable == 0);
  CHECK(s.longest == 60);
  CHECK(s.longest_clip == "clip2");
  CHECK(s.clips_ending == 1);
  CHECK(s.end_rest_min == Approx(34 / 60.0));
  CHECK(s.end_rest_max == Approx(34 / 60.0));
}
