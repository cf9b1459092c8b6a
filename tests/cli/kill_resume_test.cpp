// kill -9 at any moment of a training run, including inside every file write, and `--resume` gives the
// same weights and the same full log as a run never interrupted. MMRL_KILL_AT_WRITE=N makes the trainer
// kill itself at its N-th write point (shared/io/atomic_file.h): half a temporary written, a temporary
// complete, right after a rename, half a log record appended. N runs from 1 until a run completes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "native/onnx/onnx_policy.h"
#include "native/onnx/weights_checksum.h"

using namespace mmrl;
namespace fs = std::filesystem;

namespace {

const std::string& small_db() {
  static const std::string path = [] {
    const std::string p = test::scratch("kill_db") + "/small.mmrldb";
    const test::RunResult r = test::run_cli({"db", "build", "--synth", "--minutes", "0.5", "--out", p});
    if (r.exit_code != 0) throw std::runtime_error("cannot build the test database: " + r.output);
    return p;
  }();
  return path;
}

// Write points (shared/io/atomic_file.h) of a new run before its first iteration: config.json, run.json,
// the iteration-0 checkpoint, log.csv and log.jsonl (3 each); of an iteration: 2 records + a checkpoint.
constexpr int kSetupPoints = 5 * 3, kIterationPoints = 2 + 3;

// 4 iterations of 4 envs x 8 steps, a checkpoint after each, 2 evaluation episodes.
std::vector<std::string> train_args(const std::string& out) {
  return {"train", "--env", "plane", "--steps", "128", "--threads", "1", "--quiet", "--db", small_db(),
          "--set", "num_envs=4", "--set", "rollout_steps=8", "--set", "num_minibatches=2", "--set", "hidden=16",
          "--set", "update_epochs=2", "--set", "eval_episodes=2", "--set", "checkpoint_every=1", "--out", out};
}
std::vector<std::string> resume_args(const std::string& out) {
  return {"train", "--resume", "--quiet", "--db", small_db(), "--out", out};
}

// The log without its timing columns (wall clock differs between runs, nothing else may).
std::string csv_without_time(const std::string& path) {
  std::istringstream in(test::read_text(path));
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cols.push_back(c);
    if (cols.size() > 2) cols.erase(cols.begin() + 2);  // wall_seconds
    for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
    out += "\n";
  }
  return out;
}
std::string jsonl_without_time(const std::string& path) {
  std::istringstream in(test::read_text(path));
  std::string line, out;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    for (const char* k : {"wall_seconds", "rollout_seconds", "update_seconds", "teacher_seconds"}) j.erase(k);
    out += j.dump() + "\n";
  }
  return out;
}

struct RunFiles {
  std::string csv, jsonl, weights;
  double eval_success = -1;
};

RunFiles files_of(const std::string& dir) {
  RunFiles f;
  f.csv = csv_without_time(dir + "/log.csv");
  f.jsonl = jsonl_without_time(dir + "/log.jsonl");
  f.weights = onnx_policy::graph_checksum(test::read_text(dir + "/policy.onnx"));
  f.eval_success = nlohmann::json::parse(test::read_text(dir + "/eval.json")).at("success_ratio").get<double>();
  return f;
}

// Resumes the run to its end (a run killed before its first checkpoint is started over, as a user would).
void finish(const std::string& dir) {
  const bool has_checkpoint = fs::exists(dir + "/checkpoint.pt");
  const test::RunResult r = test::run_cli(has_checkpoint ? resume_args(dir) : train_args(dir));
  INFO(r.output);
  REQUIRE_FALSE(r.killed());
  REQUIRE(r.exit_code == 0);
}

void check_same(const std::string& dir, const RunFiles& ref) {
  const RunFiles got = files_of(dir);
  CHECK(got.weights == ref.weights);
  CHECK(got.csv == ref.csv);
  CHECK(got.jsonl == ref.jsonl);
  CHECK(got.eval_success == ref.eval_success);
  for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().extension() != ".tmp");
}

const RunFiles& reference() {
  static const RunFiles ref = [] {
    const std::string dir = test::scratch("kill_reference");
    const test::RunResult r = test::run_cli(train_args(dir));
    if (r.exit_code != 0) throw std::runtime_error("reference run failed: " + r.output);
    return files_of(dir);
  }();
  return ref;
}

}  // namespace

TEST_CASE("a run killed at every file write resumes to the uninterrupted run's weights and log", "[cli][kill]") {
  const RunFiles& ref = reference();
  REQUIRE(std::count(ref.csv.begin(), ref.csv.end(), '\n') == 5);  // header + 4 iterations
  int points = 0;
  for (int n = 1; n < 200; ++n) {
    const std::string dir = test::scratch("kill_at_" + std::to_string(n));
    const test::RunResult r = test::run_cli(train_args(dir), {"MMRL_KILL_AT_WRITE=" + std::to_string(n)});
    if (!r.killed()) {  // past the last write point: the run completed
      INFO(r.output);
      REQUIRE(r.exit_code == 0);
      check_same(dir, ref);
      break;
    }
    ++points;
    INFO("killed at write point " << n);
    finish(dir);
    check_same(dir, ref);
    fs::remove_all(dir);
  }
  // config.json, run.json, the first checkpoint, log.csv and log.jsonl started, 4 x (2 log records +
  // checkpoint), the last checkpoint, policy.onnx, eval.json: 3 points per atomic write, 1 per record.
  CHECK(points == kSetupPoints + 4 * kIterationPoints + 3 + 3 + 3);
}

TEST_CASE("a resume killed at every write of its start still resumes to the same run", "[cli][kill]") {
  const RunFiles& ref = reference();
  // First interrupted at the end of iteration 2's checkpoint, then the resume is killed at each point of
  // what it rewrites before training on: config.json, run.json, log.csv and log.jsonl (3 points each; the
  // writes after those are a new run's, killed at every point by the test above).
  const std::string after_two = "MMRL_KILL_AT_WRITE=" + std::to_string(kSetupPoints + 2 * kIterationPoints);
  for (int n = 1; n <= 4 * 3; ++n) {
    const std::string dir = test::scratch("resume_kill_at_" + std::to_string(n));
    const test::RunResult first = test::run_cli(train_args(dir), {after_two});
    REQUIRE(first.killed());
    const test::RunResult r = test::run_cli(resume_args(dir), {"MMRL_KILL_AT_WRITE=" + std::to_string(n)});
    INFO("resume killed at write point " << n);
    REQUIRE(r.killed());
    finish(dir);
    check_same(dir, ref);
    fs::remove_all(dir);
  }
}

TEST_CASE("a run killed at random moments resumes to the same run", "[cli][kill]") {
  const RunFiles& ref = reference();
  std::mt19937 rng(20240601);
  const std::string timing_dir = test::scratch("kill_timing");
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(test::run_cli(train_args(timing_dir)).exit_code == 0);
  const int full_ms = static_cast<int>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());
  std::uniform_int_distribution<int> when(1, std::max(2, full_ms));
  for (int k = 0; k < 6; ++k) {
    const std::string dir = test::scratch("kill_random_" + std::to_string(k));
    const int ms = when(rng);
    INFO("killed after " << ms << " ms of " << full_ms);
    const test::RunResult r = test::run_cli(train_args(dir), {}, ms);
    if (!r.killed()) REQUIRE(r.exit_code == 0);
    // Killed again while resuming, at a random moment too.
    if (r.killed() && fs::exists(dir + "/checkpoint.pt")) test::run_cli(resume_args(dir), {}, when(rng) / 2);
    finish(dir);
    check_same(dir, ref);
    fs::remove_all(dir);
  }
}
