#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include <onnx/onnx_pb.h>

#include "native/onnx/onnx_export.h"
#include "native/onnx/onnx_policy.h"
#include "native/ppo/agent.h"
#include "native/ppo/grid_encoder.h"
#include "native/ppo/trainer.h"
#include "native/tasks/task_env.h"
#include "shared/db/database_sources.h"
#include "shared/env/obstacle_env.h"

using namespace mmrl;

TEST_CASE("the sensor grid is found in the obstacle task's observation layout", "[ppo][encoder]") {
  const ObservationLayout layout = obstacle_observation_layout(ObstacleEnvConfig{});
  const ppo::GridShape g = ppo::sensor_grid(layout.to_json());
  const ObservationLayout::Slice* sensor = layout.find("sensor");
  REQUIRE(sensor);
  CHECK(g.begin == sensor->begin);
  CHECK(g.cells == SensorConfig{}.cells);
  CHECK(g.planes == 1 + static_cast<int>(SensorConfig{}.lookahead.size()));
  CHECK(g.size() == sensor->size);
  CHECK_THROWS_WITH(ppo::sensor_grid("{\"toy\":[]}"), Catch::Contains("not an ObservationLayout"));
}

TEST_CASE("the conv agent reads the sensor cells as a grid", "[ppo][encoder]") {
  const ObservationLayout layout = obstacle_observation_layout(ObstacleEnvConfig{});
  const ppo::GridShape g = ppo::sensor_grid(layout.to_json());
  const int d = layout.size(), A = 12, n = 3;
  torch::manual_seed(11);
  ppo::Agent agent(d, A, 32, "tanh", -0.5f, g);
  // Two unpadded 3x3 convolutions: 9x9 -> 5x5 cells of 32 channels, beside the 17 other numbers.
  const int side = g.cells - 4;
  CHECK(agent->actor_grid->out_size() == 32 * side * side + d - g.size());
  CHECK(agent->actor1->weight.size(1) == agent->actor_grid->out_size());
  CHECK(agent->critic1->weight.size(1) == agent->critic_grid->out_size());

  torch::NoGradGuard no_grad;
  const torch::Tensor obs = torch::randn({n, d});
  const torch::Tensor mean = agent->mean(obs), value = agent->value(obs);
  CHECK(mean.sizes() == torch::IntArrayRef({n, A}));
  CHECK(value.sizes() == torch::IntArrayRef({n}));

  // One cell of one predicted plane, then one number outside the sensor: both move the mean.
  auto moved = [&](int column) {
    torch::Tensor other = obs.clone();
    other.index_put_({0, column}, other.index({0, column}) + 1.0);
    const torch::Tensor m = agent->mean(other);
    CHECK(torch::equal(m.slice(0, 1, n), mean.slice(0, 1, n)));  // rows stay independent
    return (m[0] - mean[0]).abs().max().item<float>();
  };
  const int cell = g.begin + 2 * g.cells * g.cells + 4 * g.cells + 4;  // plane 2, centre cell
  CHECK(moved(cell) > 1e-6f);
  CHECK(moved(0) > 1e-6f);
  CHECK(moved(g.begin - 1) > 1e-6f);  // the goal, just before the sensor
}

TEST_CASE("encoder conv trains on the obstacle task, round-trips checkpoints and refuses the plane task", "[ppo][encoder]") {
  const Database db = build_default_database(7, 1.0, true);
  const SearchIndex index(db);
  ppo::PpoConfig c;
  c.env = "obstacles";
  c.encoder = "conv";
  c.num_envs = 4;
  c.rollout_steps = 8;
  c.hidden = 16;
  c.total_steps = 4 * 8 * 3;
  c.threads = 1;
  c.seed = 5;
  auto batch = [&] { return tasks::make_task_batch("obstacles", db, index, c.num_envs, {true, true}); };
  const std::string path = "ppo_conv_checkpoint_test.pt";

  ppo::Trainer straight(c, batch());
  for (int i = 0; i < 3; ++i) straight.iterate();
  {
    ppo::Trainer first(c, batch());
    first.iterate();
    first.save_checkpoint(path);
  }
  CHECK(ppo::Trainer::checkpoint_config(path).encoder == "conv");
  ppo::Trainer resumed(c, batch());
  resumed.load_checkpoint(path);
  CHECK(resumed.iteration() == 1);
  while (!resumed.finished()) resumed.iterate();
  CHECK(resumed.flat_parameters() == straight.flat_parameters());  // the conv layers are in the state

  auto probe = batch();
  std::vector<float> obs(c.num_envs * probe->observation_size()), a(c.num_envs * 12), b(c.num_envs * 12);
  probe->reset(3, obs.data());
  straight.act_mean(obs.data(), c.num_envs, a.data());
  resumed.act_mean(obs.data(), c.num_envs, b.data());
  CHECK(a == b);

  ppo::PpoConfig mlp = c;
  mlp.encoder = "mlp";
  ppo::Trainer dense(mlp, batch());
  CHECK_THROWS_WITH(dense.load_checkpoint(path), Catch::Contains("different config"));
  CHECK_THROWS_WITH(dense.init_from(path), Catch::Contains("encoder conv"));

  // Exported, the conv policy's graph gives the trainer's actions (the page plays this graph).
  onnx_policy::PolicyWeights w = straight.policy_weights();
  CHECK(w.grid.convs.size() == 2);
  CHECK(w.grid.begin == ppo::sensor_grid(w.meta.observation_layout_json).begin);
  ::onnx::ModelProto model;
  onnx_policy::build_model(w, model);
  std::string bytes;
  model.SerializeToString(&bytes);
  const auto exported = onnx_policy::OnnxPolicy::from_bytes(bytes, "conv policy", false);
  std::vector<float> by_onnx(a.size());
  exported.run(obs.data(), c.num_envs, by_onnx.data());
  for (size_t k = 0; k < a.size(); ++k) CHECK(by_onnx[k] == Approx(a[k]).margin(1e-5));

  ppo::PpoConfig plane = c;
  plane.env = "plane";
  CHECK_THROWS_WITH(ppo::Trainer(plane, tasks::make_task_batch("plane", db, index, c.num_envs)),
                    Catch::Contains("no \"sensor\" slice"));
  std::remove(path.c_str());
}
