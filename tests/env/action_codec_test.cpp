#include <catch2/catch.hpp>

#include "shared/db/features.h"
#include "shared/env/action_codec.h"

using namespace mmrl;

TEST_CASE("encode_action and decode_action invert each other with the database's normalization", "[env][codec]") {
  Database db;
  for (int d = 0; d < feature::kDims; ++d) {
    db.feature_mean[d] = 0.1f * d - 1.0f;
    db.feature_scale[d] = 0.5f + 0.05f * d;
  }
  float raw[12], action[12], back[12];
  for (int i = 0; i < 12; ++i) raw[i] = 0.3f * i - 1.5f;
  encode_action(db, raw, action);
  for (int i = 0; i < 12; ++i) {
    const int d = feature::kTrajectoryBegin + i;
    CHECK(action[i] == Approx((raw[i] - db.feature_mean[d]) / db.feature_scale[d]));
  }
  decode_action(db, action, back);
  for (int i = 0; i < 12; ++i) CHECK(back[i] == Approx(raw[i]).margin(1e-5));
}
