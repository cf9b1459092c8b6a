#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <onnx/checker.h>
#include <onnx/onnx_pb.h>

#include "native/onnx/onnx_export.h"
#include "native/onnx/onnx_policy.h"
#include "native/ppo/trainer.h"
#include "toy_env.h"

using namespace mmrl;

namespace {

// The toy task with a non-trivial action affine (as the motion tasks have), which export must fold in.
struct ScaledToyEnv : test::ToyGoalEnv {
  using ToyGoalEnv::ToyGoalEnv;
  void action_affine(float* offset, float* scale) const override {
    for (int j = 0; j < action_size(); ++j) offset[j] = 0.1f * j - 0.3f, scale[j] = 0.5f + 0.7f * j;
  }
};

// A briefly trained toy policy, so weights and normalizer are not at their initial values.
std::unique_ptr<ppo::Trainer> trained(const std::string& activation) {
  ppo::PpoConfig c;
  c.num_envs = 8;
  c.rollout_steps = 20;
  c.hidden = 24;
  c.total_steps = 8 * 20 * 2;
  c.threads = 1;
  c.activation = activation;
  auto t = std::make_unique<ppo::Trainer>(c, std::make_unique<ScaledToyEnv>(c.num_envs));
  while (!t->finished()) t->iterate();
  return t;
}

onnx_policy::PolicyWeights weights_of(const ppo::Trainer& t) {
  onnx_policy::PolicyWeights w = t.policy_weights();
  w.meta.database_id = 0x0123456789abcdefull;
  w.meta.command_line = "test";
  return w;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("exported ONNX passes the checker and runs like the torch actor", "[onnx]") {
  for (const std::string activation : {"tanh", "relu"}) {
    const auto t = trained(activation);
    const std::string path = "onnx_test_policy_" + activation + ".onnx";
    onnx_policy::export_onnx(weights_of(*t), path);
    ::onnx::checker::check_model(path);

    const auto policy = onnx_policy::OnnxPolicy::load(path);
    REQUIRE(policy.observation_size() == 4);
    REQUIRE(policy.action_size() == 12);
    CHECK(policy.metadata().env == "toy");
    CHECK(policy.metadata().database_id == 0x0123456789abcdefull);
    CHECK(policy.metadata().training_steps == t->global_step());

    const int n = 1000;
    std::mt19937_64 rng(11);
    std::normal_distribution<float> nd(0.0f, 2.0f);
    std::vector<float> obs(n * 4), a_onnx(n * 12), a_torch(n * 12);
    for (float& v : obs) v = nd(rng);
    policy.run(obs.data(), n, a_onnx.data());
    t->act_mean(obs.data(), n, a_torch.data());
    float worst = 0;
    for (int k = 0; k < n * 12; ++k) worst = std::max(worst, std::abs(a_onnx[k] - a_torch[k]));
    INFO(activation << ": max |onnx - torch| = " << worst);
    CHECK(worst <= 1e-5f);
    std::remove(path.c_str());
  }
}

TEST_CASE("corrupt or mismatched ONNX files are refused with a reason", "[onnx]") {
  const auto t = trained("tanh");
  const std::string path = "onnx_test_refuse.onnx";
  onnx_policy::export_onnx(weights_of(*t), path);
  const std::string good = read_bytes(path);
  std::remove(path.c_str());

  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::from_bytes("garbage bytes"), Catch::Contains("not a valid ONNX file"));
  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::from_bytes(good.substr(0, good.size() / 2)), Catch::Contains("ONNX"));
  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::load("does_not_exist.onnx"), Catch::Contains("cannot open"));

  const auto policy = onnx_policy::OnnxPolicy::from_bytes(good);
  const std::string layout = t->policy_weights().meta.observation_layout_json;
  CHECK_NOTHROW(policy.check_compatible("toy", layout, 0x0123456789abcdefull));
  CHECK_THROWS_WITH(policy.check_compatible("toy", layout, 42), Catch::Contains("database id differs"));
  CHECK_THROWS_WITH(policy.check_compatible("plane", layout, 0x0123456789abcdefull), Catch::Contains("env"));
  CHECK_THROWS_WITH(policy.check_compatible("toy", "{}", 0x0123456789abcdefull), Catch::Contains("observation layout"));

  // An ONNX model without mmrl metadata is not a policy.
  onnx_policy::PolicyWeights w = weights_of(*t);
  ::onnx::ModelProto model;
  onnx_policy::build_model(w, model);
  model.clear_metadata_props();
  std::string bare;
  model.SerializeToString(&bare);
  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::from_bytes(bare), Catch::Contains("no weights_checksum"));
  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::from_bytes(bare, "model", false), Catch::Contains("missing metadata"));

  // Unsupported ops are named.
  onnx_policy::build_model(w, model);
  model.mutable_graph()->mutable_node(2)->set_op_type("Softmax");
  std::string softmax;
  model.SerializeToString(&softmax);
  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::from_bytes(softmax, "model", false), Catch::Contains("Softmax"));
}

TEST_CASE("parity fixture holds observations and the evaluator's actions", "[onnx]") {
  const auto t = trained("tanh");
  const std::string path = "onnx_test_fixture.onnx", fixture = "onnx_test_fixture.json";
  onnx_policy::export_onnx(weights_of(*t), path);
  const auto policy = onnx_policy::OnnxPolicy::load(path);
  onnx_policy::write_parity_fixture(policy, path, fixture, 50, 3);
  const auto j = nlohmann::json::parse(read_bytes(fixture));
  const auto obs = j.at("observations").get<std::vector<float>>();
  const auto actions = j.at("actions").get<std::vector<float>>();
  REQUIRE(j.at("count") == 50);
  REQUIRE(obs.size() == 50 * 4);
  REQUIRE(actions.size() == 50 * 12);
  std::vector<float> again(actions.size());
  policy.run(obs.data(), 50, again.data());
  for (size_t k = 0; k < again.size(); ++k) CHECK(again[k] == Approx(actions[k]).margin(1e-6));
  std::remove(path.c_str());
  std::remove(fixture.c_str());
}

namespace {

// Plain loops for what a grid-reading policy computes (policy_weights.h), to check the exported graph by.
std::vector<float> reference_action(const onnx_policy::PolicyWeights& w, std::vector<float> x) {
  const int d = w.observation_size();
  for (int i = 0; i < d; ++i) x[i] = std::clamp((x[i] - w.obs_mean[i]) / w.obs_std[i], -w.obs_clip, w.obs_clip);
  const onnx_policy::GridReading& g = w.grid;
  std::vector<float> image(x.begin() + g.begin, x.begin() + g.begin + g.size());
  int channels = g.planes, side = g.cells;
  for (const onnx_policy::ConvLayer& c : g.convs) {
    const int out_side = side - c.kernel + 1;
    std::vector<float> next(static_cast<size_t>(c.out) * out_side * out_side);
    for (int o = 0; o < c.out; ++o)
      for (int r = 0; r < out_side; ++r)
        for (int q = 0; q < out_side; ++q) {
          float s = c.bias[o];
          for (int ch = 0; ch < channels; ++ch)
            for (int dy = 0; dy < c.kernel; ++dy)
              for (int dx = 0; dx < c.kernel; ++dx)
                s += image[(ch * side + r + dy) * side + q + dx] * c.weight[((o * c.in + ch) * c.kernel + dy) * c.kernel + dx];
          next[(o * out_side + r) * out_side + q] = std::tanh(s);
        }
    image = std::move(next), channels = c.out, side = out_side;
  }
  std::vector<float> h = image;
  h.insert(h.end(), x.begin(), x.begin() + g.begin);
  h.insert(h.end(), x.begin() + g.begin + g.size(), x.end());
  for (size_t l = 0; l < w.layers.size(); ++l) {
    const onnx_policy::DenseLayer& layer = w.layers[l];
    std::vector<float> y(layer.out);
    for (int r = 0; r < layer.out; ++r) {
      float s = layer.bias[r];
      for (int c = 0; c < layer.in; ++c) s += layer.weight[static_cast<size_t>(r) * layer.in + c] * h[c];
      y[r] = l + 1 < w.layers.size() ? std::tanh(s) : s;
    }
    h = std::move(y);
  }
  return h;
}

}  // namespace

TEST_CASE("a grid-reading policy exports to Slice/Reshape/Conv/Flatten/Concat and runs as written out", "[onnx]") {
  // The grid in the middle of the observation (values before and after it), 2 planes of 6 x 6 cells.
  std::mt19937 rng(9);
  std::normal_distribution<float> nd(0.0f, 0.5f);
  auto random = [&](size_t count) {
    std::vector<float> v(count);
    for (float& x : v) x = nd(rng);
    return v;
  };
  onnx_policy::PolicyWeights w;
  const int before = 3, after = 4;
  w.grid.begin = before, w.grid.planes = 2, w.grid.cells = 6;
  const int d = before + w.grid.size() + after;
  w.obs_mean = random(d);
  w.obs_std.assign(d, 1.5f);
  w.obs_clip = 5.0f;
  w.grid.convs = {{2, 5, 3, random(5 * 2 * 9), random(5)}, {5, 7, 3, random(7 * 5 * 9), random(7)}};
  const int dense_in = w.grid.dense_input_size(d);
  CHECK(dense_in == 7 * 2 * 2 + before + after);
  w.layers = {{dense_in, 10, random(10 * dense_in), random(10)}, {10, 12, random(12 * 10), random(12)}};
  w.meta.env = "toy";
  w.meta.observation_layout_json = "{}";
  w.meta.action_layout_json = "{}";

  const std::string path = "onnx_test_grid.onnx";
  onnx_policy::export_onnx(w, path);
  ::onnx::checker::check_model(path);
  const auto policy = onnx_policy::OnnxPolicy::load(path);
  std::remove(path.c_str());
  REQUIRE(policy.observation_size() == d);

  const int n = 5;
  std::vector<float> obs = random(static_cast<size_t>(n) * d), actions(n * 12);
  policy.run(obs.data(), n, actions.data());
  for (int s = 0; s < n; ++s) {
    const std::vector<float> want = reference_action(w, std::vector<float>(obs.begin() + s * d, obs.begin() + (s + 1) * d));
    for (int j = 0; j < 12; ++j) CHECK(actions[s * 12 + j] == Approx(want[j]).margin(1e-5));
  }

  onnx_policy::PolicyWeights bad = w;
  bad.grid.convs[1].in = 4;
  CHECK_THROWS_WITH(onnx_policy::export_onnx(bad, path), Catch::Contains("convolution shapes do not chain"));
  bad = w;
  bad.grid.begin = d - 10;
  CHECK_THROWS_WITH(onnx_policy::export_onnx(bad, path), Catch::Contains("does not fit the observation"));

  // A padded or strided Conv is not what the evaluator computes: refused by name.
  ::onnx::ModelProto model;
  onnx_policy::build_model(w, model);
  for (auto& node : *model.mutable_graph()->mutable_node())
    if (node.op_type() == "Conv") {
      auto* pads = node.add_attribute();
      pads->set_name("pads");
      pads->set_type(::onnx::AttributeProto::INTS);
      for (int i = 0; i < 4; ++i) pads->add_ints(1);
      break;
    }
  std::string padded;
  model.SerializeToString(&padded);
  CHECK_THROWS_WITH(onnx_policy::OnnxPolicy::from_bytes(padded, "model", false), Catch::Contains("Conv attribute 'pads'"));
}
