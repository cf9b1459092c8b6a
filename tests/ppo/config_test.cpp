#include <catch2/catch.hpp>

#include <fstream>
#include <utility>

#include "native/ppo/ppo_config.h"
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
