#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "shared/db/features.h"
#include "shared/env/env.h"

using namespace mmrl;

TEST_CASE("ActionLayout::to_json names the 12 trajectory dims in feature order", "[env][layout]") {
  auto j = nlohmann::json::parse(ActionLayout::to_json());
  CHECK(j["size"] == 12);
  CHECK(j["feature_begin"] == feature::kTrajectoryBegin);
  REQUIRE(j["names"].size() == 12);
  CHECK(j["names"][0] == "traj_pos_x_20");
  CHECK(j["names"][5] == "traj_pos_z_60");
  CHECK(j["names"][6] == "traj_dir_x_20");
  CHECK(j["frames_ahead"] == nlohmann::json({20, 40, 60}));
}

TEST_CASE("ActionLayout::to_json(db) carries the normalization to undo", "[env][layout]") {
  Database db;
  for (int d = 0; d < feature::kDims; ++d) {
    db.feature_mean[d] = 0.5f * d;
    db.feature_scale[d] = 1.0f + d;
  }
  db.feature_min.assign(feature::kDims, -3.0f);
  db.feature_max.assign(feature::kDims, 4.0f);
  db.id = 0xabcdefull;
  auto j = nlohmann::json::parse(ActionLayout::to_json(db));
  REQUIRE(j["mean"].size() == 12);
  CHECK(j["mean"][3].get<float>() == Approx(db.feature_mean[feature::kTrajectoryBegin + 3]));
  CHECK(j["scale"][11].get<float>() == Approx(db.feature_scale[26]));
  CHECK(j["min"][0].get<float>() == -3.0f);
  CHECK(j["database_id"] == std::to_string(db.id));
}

TEST_CASE("ObservationLayout::to_json lists slices and params, escaping text", "[env][layout]") {
  ObservationLayout l;
  l.slices.push_back({"character", 0, 15, "c \"quoted\"\nline"});
  l.slices.push_back({"goal", 15, 2, "g"});
  l.params.push_back({"goal_obs_scale", 0.2});
  CHECK(l.size() == 17);
  auto j = nlohmann::json::parse(l.to_json());
  CHECK(j["size"] == 17);
  REQUIRE(j["slices"].size() == 2);
  CHECK(j["slices"][0]["description"] == "c \"quoted\"\nline");
  CHECK(j["slices"][1]["begin"] == 15);
  CHECK(j["params"]["goal_obs_scale"].get<double>() == Approx(0.2));
}
