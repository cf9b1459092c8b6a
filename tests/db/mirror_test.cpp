// Mirroring adds a reflected copy of every clip (uses mirror_clip from shared/bvh).
#include <catch2/catch.hpp>

#include "shared/db/database.h"
#include "shared/db/database_stats.h"
#include "test_motion.h"

using namespace mmrl;

TEST_CASE("mirror adds reflected clips with reflected features", "[db][mirror]") {
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::varied_walk(m.skeleton, 300, 0.5f));
  // Asymmetric pose so left/right swapping is visible: the left knee bends more.
  for (int f = 0; f < m.clips[0].frames; ++f) m.clips[0].rotations[size_t(f) * 11 + 2] = quat_from_angle_axis(0.6f, Vec3::UnitX());
  Database db = build_database(m, test::leg_roles());  // mirror on by default
  REQUIRE(db.clip_names.size() == 2);
  CHECK(db.clip_names[1] == "varied_mirror");
  CHECK(db.frames == 600);
  CHECK(clip_heading_change(db, 1) == Approx(-clip_heading_change(db, 0)).margin(1e-3));
  CHECK(std::abs(clip_heading_change(db, 0)) > 0.1f);
  CHECK(clip_mean_speed(db, 1) == Approx(clip_mean_speed(db, 0)).epsilon(1e-3));

  // Reflection across the character's YZ plane: x flips, left and right swap.
  const int swap[27] = {3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26};
  auto is_x = [](int d) { return d < 15 ? d % 3 == 0 : (d - 15) % 2 == 0; };
  for (int f : {10, 100, 200, 290}) {
    float a[27], b[27];
    compute_raw_features(db, f, a);
    compute_raw_features(db, 300 + f, b);
    for (int d = 0; d < 27; ++d) {
      INFO("frame " << f << " dim " << d);
      CHECK(b[d] == Approx(is_x(d) ? -a[swap[d]] : a[swap[d]]).margin(2e-3));
    }
    CHECK(db.contacts[300 + f][0] == db.contacts[f][1]);
  }
}
