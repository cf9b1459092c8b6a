// Foot contact labels: low and slow feet are down, raised or sliding feet are not.
#include <catch2/catch.hpp>

#include "shared/db/database.h"
#include "shared/db/database_stats.h"
#include "test_motion.h"

using namespace mmrl;

namespace {

// Stands still; the right leg lifts forward (foot ~0.45 m up) during frames [30, 60).
Clip lift_right_leg(const Skeleton& s, float ground) {
  return test::make_clip(s, "lift", 90, [&](int f, Vec3* P, Quat* R) {
    P[0] = Vec3(0, 0.9f + ground, 0);
    if (f >= 30 && f < 60) R[5] = quat_from_angle_axis(-1.05f, Vec3::UnitX());
  });
}

Database single_clip_db(const Clip& c) {
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(c);
  DatabaseBuildOptions o;
  o.mirror = false;
  return build_database(m, test::leg_roles(), o);
}

}  // namespace

TEST_CASE("a planted foot is in contact, a lifted one is not", "[db][contacts]") {
  for (float ground : {0.0f, 1.5f}) {  // ground level is relative to the clip's lowest foot
    INFO("ground " << ground);
    Motion m;
    m.skeleton = test::leg_skeleton();
    Database db = single_clip_db(lift_right_leg(m.skeleton, ground));
    for (int f = 0; f < 90; ++f) {
      INFO("frame " << f);
      CHECK(db.contacts[f][0] == 1);
      if (f < 27 || f >= 63) CHECK(db.contacts[f][1] == 1);
      if (f >= 32 && f < 58) CHECK(db.contacts[f][1] == 0);
    }
    DatabaseStats s = compute_database_stats(db);
    CHECK(s.contact_ratio[0] == 1.0);
    CHECK(s.contact_ratio[1] > 0.55);
    CHECK(s.contact_ratio[1] < 0.75);
    CHECK(s.contact_foot_speed < 0.05);  // nothing slides while down
  }
}

TEST_CASE("feet sliding over the ground faster than the threshold are not in contact", "[db][contacts]") {
  Motion m;
  m.skeleton = test::leg_skeleton();
  Database db = single_clip_db(test::straight_walk(m.skeleton, 120, 1.0f, 0.3f));
  for (int f = 0; f < 120; ++f) CHECK((db.contacts[f][0] == 0 && db.contacts[f][1] == 0));
  // Slow sliding (0.1 m/s) counts as contact, and the skating figure shows that speed.
  Database slow = single_clip_db(test::straight_walk(m.skeleton, 120, 0.1f, 0.3f));
  DatabaseStats s = compute_database_stats(slow);
  CHECK(s.contact_ratio[0] == 1.0);
  CHECK(s.contact_foot_speed == Approx(0.1).epsilon(0.02));
  CHECK(s.contact_foot_cm_per_frame == Approx(0.1 * 100 / 60).epsilon(0.02));
}
