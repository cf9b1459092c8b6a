#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

#include "native/ppo/ppo_config.h"
#include "shared/db/database_sources.h"
#include "shared/env/curriculum.h"
#include "shared/env/obstacle_env.h"
#include "test_paths.h"

using namespace mmrl::ppo;

TEST_CASE("config round-trips through JSON and takes overrides", "[ppo][config]") {
  PpoConfig c;
  apply_override(c, "num_envs=8");
  apply_override(c, "activation=relu");
  apply_override(c, "anneal_lr=false");
  apply_override(c, "learning_rate=0.01");
  const PpoConfig back = config_from_json(to_json(c));
  CHECK(back.num_envs == 8);
  CHECK(back.activation == "relu");
  CHECK_FALSE(back.anneal_lr);
  CHECK(back.learning_rate == Approx(0.01f));
  CHECK(to_json(back) == to_json(c));
}

TEST_CASE("bad config input is refused with a message", "[ppo][config]") {
  PpoConfig c;
  CHECK_THROWS_WITH(apply_override(c, "nope=1"), Catch::Contains("unknown key 'nope'"));
  CHECK_THROWS_WITH(apply_override(c, "num_envs=abc"), Catch::Contains("num_envs"));
  CHECK_THROWS_WITH(apply_override(c, "num_envs=0"), Catch::Contains("num_envs must be > 0"));
  CHECK_THROWS_WITH(apply_override(c, "justtext"), Catch::Contains("key=value"));
  CHECK_THROWS_WITH(config_from_json("{\"gamma\": \"high\"}"), Catch::Contains("gamma"));
  CHECK_THROWS_WITH(config_from_json("{\"gama\": 0.9}"), Catch::Contains("unknown key 'gama'"));
  CHECK_THROWS_WITH(config_from_json("{not json"), Catch::Contains("not valid JSON"));
  // Each bad teacher setting on a fresh config, refused with a message naming the key.
  const std::pair<const char*, const char*> bad[] = {
      {"teacher=oracle", "teacher must be"},       {"bc_coef=-1", "bc_coef"},
      {"teacher_momentum=2", "teacher_momentum"},  {"bc_steps=-1", "bc_steps"},
      {"teacher_labels=0", "teacher_labels"},      {"encoder=cnn", "encoder must be \"mlp\" or \"conv\""}};
  for (const auto& b : bad) {
    PpoConfig fresh;
    CHECK_THROWS_WITH(apply_override(fresh, b.first), Catch::Contains(b.second));
  }
  PpoConfig t;
  apply_override(t, "teacher=planner");
  apply_override(t, "bc_steps=500000");
  CHECK(config_from_json(to_json(t)).teacher == "planner");
  CHECK(config_from_json(to_json(t)).bc_steps == 500000);
  PpoConfig conv;
  apply_override(conv, "encoder=conv");
  CHECK(config_from_json(to_json(conv)).encoder == "conv");
  CHECK(PpoConfig{}.encoder == "mlp");
}

TEST_CASE("configs/plane.json is the built-in default", "[ppo][config]") {
  const PpoConfig file = load_config(mmrl::test::source_dir() + "/configs/plane.json");
  CHECK(to_json(file) == to_json(PpoConfig{}));
}

TEST_CASE("the obstacle scene keys reach the task's envs and are checked", "[ppo][config][obstacles]") {
  PpoConfig c;
  apply_override(c, "obstacle_count=37");
  apply_override(c, "obstacle_arena=24");
  apply_override(c, "obstacle_max_speed=1.6");
  CHECK(config_from_json(to_json(c)).obstacle_count == 37);
  const mmrl::tasks::TaskOptions o = task_options(c);
  CHECK(o.field.count == 37);
  CHECK(o.field.arena == 24.0f);
  CHECK(o.field.max_speed == Approx(1.6f));

  const mmrl::Database db = mmrl::build_default_database(7, 1.0, true);
  const mmrl::SearchIndex index(db);
  auto batch = mmrl::tasks::make_task_batch("obstacles", db, index, 4, o);
  batch->set_level(mmrl::kCurriculumMaxLevel);
  std::vector<float> obs(static_cast<size_t>(4 * batch->observation_size()));
  batch->reset(5, obs.data());
  const auto* env = dynamic_cast<const mmrl::ObstacleEnv*>(batch->env(0));
  REQUIRE(env != nullptr);
  CHECK(env->obstacles().size() == 37u);
  float fastest = 0.0f;
  for (const mmrl::Obstacle& d : env->obstacles()) {
    CHECK(std::abs(d.position.x()) <= 12.0f);  // inside the 24 m arena centred on the start
    CHECK(std::abs(d.position.y()) <= 12.0f);
    fastest = std::max(fastest, d.velocity.norm());
  }
  CHECK(fastest > 0.8f);  // the default scene's cap, exceeded at 1.6 m/s over 37 draws
  CHECK(fastest <= 1.6f + 1e-4f);
  // The observation layout names the count the policy was trained with.
  CHECK(batch->observation_layout_json().find("\"obstacle_count\":37") != std::string::npos);

  PpoConfig bad_count, bad_arena, bad_speed;  // apply_override validates after assigning: one config per check
  CHECK_THROWS_WITH(apply_override(bad_count, "obstacle_count=-1"), Catch::Contains("count must be >= 0"));
  CHECK_THROWS_WITH(apply_override(bad_arena, "obstacle_arena=0"), Catch::Contains("arena must be > 0"));
  CHECK_THROWS_WITH(apply_override(bad_speed, "obstacle_max_speed=1e9"), Catch::Contains("obstacle_max_speed"));
}

TEST_CASE("sensor_lookahead sets the sensor's predicted planes, none gives the paper's sensor", "[ppo][config][obstacles]") {
  const mmrl::Database db = mmrl::build_default_database(7, 1.0, true);
  const mmrl::SearchIndex index(db);
  auto observed = [&](const PpoConfig& c) {
    return mmrl::tasks::make_task_batch("obstacles", db, index, 2, task_options(c))->observation_size();
  };
  PpoConfig paper, two;
  CHECK(observed(paper) == 15 + 2 + 4 * 81);  // the default: now and +0.5, +1, +1.5 s
  apply_override(paper, "sensor_lookahead=[]");
  CHECK(config_from_json(to_json(paper)).sensor_lookahead.empty());
  CHECK(observed(paper) == 98);
  apply_override(two, "sensor_lookahead=[1, 2]");
  CHECK(observed(two) == 15 + 2 + 3 * 81);
  CHECK(mmrl::tasks::make_task_batch("obstacles", db, index, 2, task_options(two))
            ->observation_layout_json()
            .find("\"sensor_lookahead_1\":2") != std::string::npos);
  PpoConfig bad;
  CHECK_THROWS_WITH(apply_override(bad, "sensor_lookahead=[0.5, 9]"), Catch::Contains("sensor_lookahead"));
  CHECK_THROWS_WITH(apply_override(bad, "sensor_lookahead=0.5"), Catch::Contains("wrong type"));
}
