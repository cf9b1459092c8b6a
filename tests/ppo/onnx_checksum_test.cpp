// A damaged policy file does not run: the exporter stores a checksum of the graph (weights included) in
// the metadata and the loader refuses a file that does not match it. Before the checksum, 140 of 240
// damaged copies of plane.onnx ran with altered weights.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <onnx/onnx_pb.h>

#include "native/onnx/onnx_export.h"
#include "native/onnx/onnx_policy.h"
#include "native/onnx/weights_checksum.h"
#include "test_paths.h"

using namespace mmrl;
using onnx_policy::OnnxPolicy;

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

onnx_policy::PolicyWeights small_weights() {
  onnx_policy::PolicyWeights w;
  w.obs_mean = {0.1f, -0.2f, 0.3f};
  w.obs_std = {1.0f, 2.0f, 0.5f};
  w.obs_clip = 5.0f;
  w.layers.push_back({3, 4, {0.1f, 0.2f, -0.3f, 0.4f, 0.5f, -0.6f, 0.7f, 0.8f, -0.9f, 1.0f, 1.1f, -1.2f}, {0, 0.1f, 0.2f, 0.3f}});
  w.layers.push_back({4, 12, std::vector<float>(48, 0.25f), std::vector<float>(12, -0.5f)});
  w.meta.env = "plane";
  w.meta.observation_layout_json = "{}";
  w.meta.action_layout_json = "{}";
  return w;
}

std::vector<float> actions(const OnnxPolicy& p, const std::vector<float>& obs) {
  std::vector<float> out(obs.size() / p.observation_size() * p.action_size());
  p.run(obs.data(), static_cast<int>(obs.size() / p.observation_size()), out.data());
  return out;
}

}  // namespace

TEST_CASE("export stamps the weights checksum and the loader checks it", "[onnx][checksum]") {
  const std::string path = "onnx_checksum_small.onnx";
  onnx_policy::export_onnx(small_weights(), path);
  const std::string good = read_bytes(path);
  const OnnxPolicy p = OnnxPolicy::from_bytes(good);
  CHECK(p.metadata_props().at("weights_checksum") == onnx_policy::graph_checksum(good));
  CHECK_THAT(p.metadata_props().at("weights_checksum"), Catch::StartsWith("fnv1a64:"));

  // One weight changed by one bit: still a valid model, refused by its checksum.
  const std::string weight_bytes(reinterpret_cast<const char*>(small_weights().layers[0].weight.data()), 12 * 4);
  const size_t at = good.find(weight_bytes);
  REQUIRE(at != std::string::npos);
  std::string damaged = good;
  damaged[at + 5] ^= 0x10;
  CHECK_THROWS_WITH(OnnxPolicy::from_bytes(damaged, "x.onnx"),
                    Catch::Contains("x.onnx: the weights do not match their checksum (the file is damaged)"));
  // A checksum that is there is always checked, even where an old file without one is allowed.
  CHECK_THROWS_WITH(OnnxPolicy::from_bytes(damaged, "x.onnx", false), Catch::Contains("do not match their checksum"));

  // Without a checksum: refused, and `mmrl export --from` adds one without touching the graph.
  ::onnx::ModelProto model;
  onnx_policy::build_model(small_weights(), model);
  std::string bare;
  model.SerializeToString(&bare);
  CHECK_THROWS_WITH(OnnxPolicy::from_bytes(bare, "old.onnx"), Catch::Contains("old.onnx: no weights_checksum"));
  std::ofstream("onnx_checksum_old.onnx", std::ios::binary) << bare;
  onnx_policy::restamp_onnx("onnx_checksum_old.onnx", "onnx_checksum_new.onnx");
  const std::string stamped = read_bytes("onnx_checksum_new.onnx");
  CHECK(stamped.compare(0, bare.size(), bare) == 0);  // the old bytes, then the metadata entry
  CHECK(onnx_policy::graph_checksum(stamped) == onnx_policy::graph_checksum(bare));
  CHECK_NOTHROW(OnnxPolicy::from_bytes(stamped));
  // A second checksum entry, or re-stamping a damaged stamped file, is refused.
  CHECK_THROWS_WITH(onnx_policy::stamp_weights_checksum(stamped), Catch::Contains("already holds"));
  std::ofstream("onnx_checksum_damaged.onnx", std::ios::binary) << damaged;
  CHECK_THROWS_WITH(onnx_policy::restamp_onnx("onnx_checksum_damaged.onnx", "onnx_checksum_x.onnx"),
                    Catch::Contains("do not match their checksum"));
  for (const char* f : {"onnx_checksum_small.onnx", "onnx_checksum_old.onnx", "onnx_checksum_new.onnx", "onnx_checksum_damaged.onnx"})
    std::remove(f);
}

TEST_CASE("240 damaged copies of the shipped plane policy: none runs with altered weights", "[onnx][checksum]") {
  const std::string good = read_bytes(test::source_dir() + "/web/public/policies/plane.onnx");
  REQUIRE(!good.empty());
  const OnnxPolicy original = OnnxPolicy::from_bytes(good, "plane.onnx");
  std::mt19937 rng(240);
  std::vector<float> obs(static_cast<size_t>(original.observation_size()) * 16);
  std::normal_distribution<float> nd(0.0f, 1.0f);
  for (float& v : obs) v = nd(rng);
  const std::vector<float> want = actions(original, obs);

  int refused = 0, same = 0;
  std::uniform_int_distribution<size_t> pos(0, good.size() - 1);
  for (int k = 0; k < 240; ++k) {
    std::string bad = good;
    switch (k % 4) {
      case 0: bad[pos(rng)] ^= static_cast<char>(1 << (k % 8)); break;           // one flipped bit
      case 1: for (int i = 0, at = static_cast<int>(pos(rng)); i < 8 && at + i < static_cast<int>(bad.size()); ++i)
                bad[at + i] = static_cast<char>(rng()); break;                       // 8 random bytes
      case 2: bad.resize(pos(rng)); break;                                           // truncated
      case 3: { const size_t at = pos(rng) & ~size_t(3);                             // a float made huge
                const float huge = 1e30f; bad.replace(at, 4, reinterpret_cast<const char*>(&huge), 4); } break;
    }
    try {
      const OnnxPolicy p = OnnxPolicy::from_bytes(bad, "damaged.onnx");
      // Accepted: the damage missed the graph (say, the command line in the metadata), so the weights are
      // the original's and so are the actions.
      REQUIRE(p.observation_size() == original.observation_size());
      CHECK(actions(p, obs) == want);
      ++same;
    } catch (const std::runtime_error&) {
      ++refused;
    }
  }
  INFO(refused << " refused, " << same << " accepted with the original weights");
  CHECK(refused + same == 240);
  CHECK(refused >= 200);
}

TEST_CASE("every shipped policy carries its weights checksum and loads", "[onnx][checksum]") {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(test::source_dir() + "/web/public/policies")) {
    if (e.path().extension() != ".onnx") continue;
    INFO(e.path().string());
    const std::string bytes = read_bytes(e.path().string());
    CHECK(onnx_policy::stored_weights_checksum(bytes) == onnx_policy::graph_checksum(bytes));
    const OnnxPolicy p = OnnxPolicy::load(e.path().string());
    CHECK(p.metadata_props().count(onnx_policy::kWeightsChecksumKey) == 1);
    ++n;
  }
  CHECK(n >= 3);  // plane, obstacles and the CMU plane policy
}

TEST_CASE("a policy file whose weights hold NaN is refused even when its checksum matches", "[onnx][checksum]") {
  // The checksum proves the weights are the ones exported, not that they are numbers: a run that
  // diverged exports NaN weights with a checksum that matches them.
  onnx_policy::PolicyWeights w = small_weights();
  w.layers[1].weight[5] = std::numeric_limits<float>::quiet_NaN();
  ::onnx::ModelProto model;
  onnx_policy::build_model(w, model);
  std::string bytes;
  model.SerializeToString(&bytes);
  if (onnx_policy::stored_weights_checksum(bytes).empty()) bytes = onnx_policy::stamp_weights_checksum(bytes);
  REQUIRE_NOTHROW(onnx_policy::verify_weights_checksum(bytes, "nan.onnx"));
  CHECK_THROWS_WITH(OnnxPolicy::from_bytes(bytes, "nan.onnx"), Catch::Contains("holds NaN/inf"));
}
