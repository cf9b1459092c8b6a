// `mmrl eval --checkpoint`: a run's checkpoint played by the trainer's own network; it must give what the
// exported policy gives, for the dense network and for encoder conv.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.h"

using namespace mmrl;
namespace fs = std::filesystem;

namespace {

std::string small_db() {
  const std::string p = test::scratch("eval_ckpt_db") + "/small.mmrldb";
  const test::RunResult r = test::run_cli({"db", "build", "--synth", "--minutes", "0.5", "--out", p});
  if (r.exit_code != 0) throw std::runtime_error("cannot build the test database: " + r.output);
  return p;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

// A few iterations of a tiny network, 4 evaluation episodes.
std::vector<std::string> tiny_train(const std::string& env, const std::string& db, const std::string& out) {
  return {"train", "--env", env, "--steps", "64", "--threads", "1", "--quiet", "--db", db,
          "--set", "num_envs=4", "--set", "rollout_steps=8", "--set", "num_minibatches=2", "--set", "hidden=16",
          "--set", "update_epochs=2", "--set", "eval_episodes=4", "--out", out};
}

}  // namespace

TEST_CASE("eval --checkpoint plays a run as its exported policy does, and an encoder conv run", "[cli][eval]") {
  const std::string db = small_db(), dir = test::scratch("eval_ckpt");
  const std::string plane = dir + "/plane", obstacles = dir + "/conv";

  REQUIRE(test::run_cli(tiny_train("plane", db, plane)).exit_code == 0);
  const std::vector<std::string> common = {"eval", "--db", db, "--episodes", "6", "--no-quality"};
  auto eval = [&](std::vector<std::string> what, const std::string& json) {
    std::vector<std::string> args = common;
    args.insert(args.end(), what.begin(), what.end());
    args.insert(args.end(), {"--json", json});
    const test::RunResult r = test::run_cli(args);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return read_json(json);
  };
  const nlohmann::json by_onnx = eval({"--policy", plane + "/policy.onnx"}, dir + "/onnx.json");
  const nlohmann::json by_ckpt = eval({"--checkpoint", plane + "/checkpoint.pt"}, dir + "/ckpt.json");
  CHECK(by_ckpt["successes"] == by_onnx["successes"]);
  CHECK(by_ckpt["time_mean"].get<double>() == Approx(by_onnx["time_mean"].get<double>()));
  CHECK(by_ckpt["mean_return"].get<double>() == Approx(by_onnx["mean_return"].get<double>()).epsilon(1e-4));

  std::vector<std::string> conv = tiny_train("obstacles", db, obstacles);
  conv.insert(conv.end() - 2, {"--set", "encoder=conv"});
  const test::RunResult trained = test::run_cli(conv);
  INFO(trained.output);
  REQUIRE(trained.exit_code == 0);
  const nlohmann::json at_end = read_json(obstacles + "/eval.json");
  CHECK(at_end["controller"] == "policy.onnx");  // exported, then evaluated through the ONNX evaluator
  std::vector<std::string> again = {"eval", "--db", db, "--episodes", "4", "--checkpoint", obstacles + "/checkpoint.pt",
                                    "--json", dir + "/conv.json"};
  REQUIRE(test::run_cli(again).exit_code == 0);
  CHECK(read_json(dir + "/conv.json")["successes"] == at_end["successes"]);
  CHECK(read_json(dir + "/conv.json")["mean_return"].get<double>() == Approx(at_end["mean_return"].get<double>()));

  const test::RunResult both = test::run_cli({"eval", "--db", db, "--checkpoint", plane + "/checkpoint.pt",
                                              "--policy", plane + "/policy.onnx"});
  CHECK(both.exit_code != 0);
  CHECK_THAT(both.output, Catch::Contains("exactly one of --policy, --checkpoint or --controller"));
  const test::RunResult export_conv = test::run_cli({"export", "--run", obstacles, "--out", dir + "/conv.onnx"});
  INFO(export_conv.output);
  CHECK(export_conv.exit_code == 0);
  CHECK(test::read_text(dir + "/conv.onnx") == test::read_text(obstacles + "/policy.onnx"));
}
