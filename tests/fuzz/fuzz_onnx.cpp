// libFuzzer target: the ONNX policy loader and evaluator. The checksum check runs first, as in the CLI;
// then the loader runs without it, so mutated graphs reach the graph checks and the evaluator. A policy
// that loads must run on any observation without a crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "native/onnx/onnx_policy.h"
#include "native/onnx/weights_checksum.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    mmrl::onnx_policy::verify_weights_checksum(bytes, "fuzz.onnx");
  } catch (const std::runtime_error&) {
  }
  try {
    const auto p = mmrl::onnx_policy::OnnxPolicy::from_bytes(bytes, "fuzz.onnx", false);
    if (p.observation_size() > 4096) return 0;
    std::vector<float> obs(static_cast<size_t>(p.observation_size()) * 2, 0.5f), out(static_cast<size_t>(p.action_size()) * 2);
    p.run(obs.data(), 2, out.data());
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
