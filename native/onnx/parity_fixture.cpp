// The fixture the wasm/node parity test reads: random observations and the native evaluator's
// actions for them, so onnxruntime-web can be checked against this build on the same file.
#include <fstream>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "shared/anim/rng.h"
#include "native/onnx/onnx_policy.h"
#include "shared/io/atomic_file.h"

namespace mmrl::onnx_policy {

void write_parity_fixture(const OnnxPolicy& policy, const std::string& policy_path, const std::string& out_path,
                          int count, uint64_t seed) {
  if (count <= 0) throw std::invalid_argument("parity fixture: count must be > 0");
  const int d = policy.observation_size(), a = policy.action_size();
  std::mt19937_64 rng(seed);
  // Normalized features are ~N(0, 1) and the goal term is small: N(0, 1.5) covers both and beyond.
  mmrl::rng::Normal normal;
  std::vector<float> obs(static_cast<size_t>(count) * d), actions(static_cast<size_t>(count) * a);
  for (float& v : obs) v = 1.5f * normal(rng);
  policy.run(obs.data(), count, actions.data());

  nlohmann::json j;
  j["policy"] = policy_path;
  j["input"] = "obs";
  j["output"] = "action";
  j["count"] = count;
  j["observation_size"] = d;
  j["action_size"] = a;
  j["seed"] = seed;
  j["database_id"] = policy.metadata_props().at("database_id");
  j["tolerance"] = 1e-4;
  j["observations"] = obs;  // flat, row-major count x observation_size
  j["actions"] = actions;   // flat, row-major count x action_size
  io::write_file_atomic(out_path, j.dump() + "\n");
}

}  // namespace mmrl::onnx_policy
