// `mmrl parity-fixture`: random observations + the native ONNX evaluator's actions, as JSON,
// for the node test that runs the same file in onnxruntime-web.
#include <cstdio>
#include <memory>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/onnx/onnx_policy.h"

namespace {

struct FixtureArgs { std::string policy, out; int count = 1000; uint64_t seed = 1; };

mmrl::cli::Registrar reg("parity-fixture", [](CLI::App& app) {
  auto a = std::make_shared<FixtureArgs>();
  CLI::App* cmd = app.add_subcommand("parity-fixture", "Write observations and native ONNX actions for the wasm parity test");
  cmd->add_option("--policy", a->policy, "ONNX policy file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "JSON file to write")->required();
  cmd->add_option("--count", a->count, "observations")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000));
  cmd->add_option("--seed", a->seed, "random seed")->capture_default_str()->check(mmrl::cli::any_seed());
  cmd->callback([a] {
    const auto policy = mmrl::onnx_policy::OnnxPolicy::load(a->policy);
    mmrl::onnx_policy::write_parity_fixture(policy, a->policy, a->out, a->count, a->seed);
    std::printf("wrote %s: %d observations of %d -> actions of %d\n", a->out.c_str(), a->count,
                policy.observation_size(), policy.action_size());
  });
});

}  // namespace
