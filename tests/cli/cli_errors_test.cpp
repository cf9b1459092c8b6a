// The CLI on bad input, as a careless user or an attacker gives it: every numeric option has a range and
// a clear error outside it, unwritable outputs are refused before the work, damaged inputs are refused
// with a message, and nothing is half-written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "bvh/biped.h"
#include "cli/cli_run.h"
#include "shared/bvh/bvh_writer.h"
#include "test_paths.h"

using namespace mmrl;
namespace fs = std::filesystem;

namespace {

// A small database shared by the tests that need one (built once per test binary run).
const std::string& small_db() {
  static const std::string path = [] {
    const std::string dir = test::scratch("small_db");
    const std::string p = dir + "/small.mmrldb";
    const test::RunResult r = test::run_cli({"db", "build", "--synth", "--minutes", "0.5", "--out", p});
    if (r.exit_code != 0) throw std::runtime_error("cannot build the test database: " + r.output);
    return p;
  }();
  return path;
}

void refused(const std::vector<std::string>& args, const std::string& says) {
  INFO("mmrl " << [&] { std::string s; for (auto& a : args) s += a + " "; return s; }());
  const test::RunResult r = test::run_cli(args);
  INFO(r.output);
  CHECK(r.signal == 0);  // no crash
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.output, Catch::Contains(says));
}

}  // namespace

TEST_CASE("thread counts beyond 1..64 are refused before any thread starts", "[cli][bounds]") {
  const std::string out = test::scratch("threads");
  refused({"train", "--threads", "100000", "--out", out + "/r"}, "--threads: '100000' is not a number in 1..64");
  refused({"train", "--threads", "0", "--out", out + "/r"}, "in 1..64");
  refused({"train", "--set", "threads=100000", "--steps", "64", "--out", out + "/r"}, "threads must be in 1..64");
  refused({"bench", "train", "--threads", "65"}, "in 1..64");
  CHECK_FALSE(fs::exists(out + "/r/checkpoint.pt"));
}

TEST_CASE("overflowing or out-of-range numbers are refused, not clamped or wrapped", "[cli][bounds]") {
  const std::string out = test::scratch("numbers") + "/r";
  refused({"train", "--steps", "99999999999999999999", "--out", out}, "--steps: '99999999999999999999' is not a number in 1..10000000000");
  refused({"train", "--steps", "-5", "--out", out}, "--steps");
  refused({"train", "--seed", "-1", "--out", out}, "--seed: '-1' is not a number");
  refused({"train", "--set", "total_steps=99999999999999999999", "--out", out}, "total_steps");
  refused({"train", "--set", "num_envs=1e12", "--out", out}, "num_envs");
  refused({"train", "--set", "learning_rate=1e39", "--out", out}, "learning_rate");
  refused({"eval", "--controller", "baseline", "--episodes", "2000000000"}, "--episodes: '2000000000' is not a number in 1..100000");
  refused({"eval", "--controller", "baseline", "--action-noise", "nan"}, "--action-noise: 'nan' is not a number");
  refused({"eval", "--controller", "planner", "--planner-speeds", "1,inf"}, "--planner-speeds: 'inf'");
  refused({"eval", "--controller", "baseline", "--env", "obstacles", "--arena", "5"}, "--arena: '5' is not a number in 10");
  refused({"eval", "--controller", "baseline", "--env", "obstacles", "--obstacle-count", "-3"}, "--obstacle-count");
  refused({"train", "--env", "obstacles", "--set", "obstacle_count=-1", "--out", out}, "count must be >= 0");
  refused({"db", "build", "--synth", "--minutes", "1e9", "--out", out + ".mmrldb"}, "--minutes");
  refused({"bench", "search", "--frames", "4000000000"}, "--frames");
}

TEST_CASE("an unwritable output is refused before the work, never ignored", "[cli][files]") {
  refused({"eval", "--controller", "baseline", "--episodes", "1", "--db", small_db(), "--json", "/proc/nope/x.json"},
          "cannot write /proc/nope/x.json");
  refused({"db", "build", "--synth", "--minutes", "0.1", "--out", "/proc/nope/x.mmrldb"}, "cannot write /proc/nope/x.mmrldb");
  refused({"train", "--steps", "64", "--out", "/proc/nope/run"}, "/proc/nope");
  // A file written is whole: eval --json where it can write.
  const std::string json = test::scratch("eval_json") + "/e.json";
  const test::RunResult r = test::run_cli({"eval", "--controller", "baseline", "--episodes", "2", "--db", small_db(), "--json", json});
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(test::read_text(json), Catch::Contains("\"success_ratio\""));
  CHECK_FALSE(fs::exists(json + ".tmp"));
}

TEST_CASE("db build refuses BVH files no task can use, and broken ones without crashing", "[cli][db]") {
  const std::string dir = test::scratch("db_build");
  const Skeleton s = test::biped();
  save_bvh_file(dir + "/two_frames.bvh", make_bvh_document(s, test::biped_walk(s, 2, 30.0f)));
  refused({"db", "build", "--bvh", dir + "/two_frames.bvh", "--out", dir + "/x.mmrldb"}, "no frame is searchable");
  CHECK_FALSE(fs::exists(dir + "/x.mmrldb"));
  // The fuzzers' crashers, through the CLI: a clean error each, no signal.
  const std::string corpus = test::source_dir() + "/tests/bvh/corpus/";
  refused({"db", "build", "--bvh", corpus + "tiny_frame_time.bvh", "--out", dir + "/y.mmrldb"}, "frame time of 0.0001..1 s");
  refused({"db", "build", "--bvh", corpus + "huge_frame_time.bvh", "--out", dir + "/y.mmrldb"}, "frame time of 0.0001..1 s");
  CHECK_FALSE(fs::exists(dir + "/y.mmrldb"));
}

namespace {

// A few PPO iterations on the obstacle task, teacher off, with one config override; returns the run directory.
std::string tiny_obstacle_run(const std::string& name, const std::string& set) {
  const std::string dir = test::scratch(name);
  const test::RunResult t = test::run_cli({"train", "--env", "obstacles", "--steps", "256", "--threads", "1", "--quiet",
                                           "--set", "num_envs=8", "--set", "rollout_steps=16", "--set", "teacher=",
                                           "--set", "eval_episodes=4", "--set", set, "--db", small_db(), "--out", dir});
  INFO(t.output);
  REQUIRE(t.exit_code == 0);
  return dir;
}

}  // namespace

TEST_CASE("an obstacle policy names the scene it trained in and plays in another when asked", "[cli][obstacles]") {
  const std::string dir = tiny_obstacle_run("scene_policy", "obstacle_count=30");
  const std::string policy = dir + "/policy.onnx";
  // In its own scene: no notice.
  const test::RunResult own = test::run_cli({"eval", "--policy", policy, "--episodes", "4", "--obstacle-count", "30",
                                             "--db", small_db()});
  INFO(own.output);
  CHECK(own.exit_code == 0);
  CHECK_THAT(own.output, Catch::Contains("30 discs, 16.0 m arena"));
  CHECK_THAT(own.output, !Catch::Contains("policy trained with"));
  // In the task's default scene: played, and said so.
  const test::RunResult other = test::run_cli({"eval", "--policy", policy, "--episodes", "4", "--db", small_db()});
  INFO(other.output);
  CHECK(other.exit_code == 0);
  CHECK_THAT(other.output, Catch::Contains("policy trained with 30 discs in a 16.0 m arena, played with 100 in 16.0 m"));
  CHECK_THAT(other.output, Catch::Contains("success ratio"));
  // The run's checkpoint says the same, from the run's own config (which also knows the discs' speed).
  const std::string checkpoint = dir + "/checkpoint.pt";
  const test::RunResult ckpt_own = test::run_cli({"eval", "--checkpoint", checkpoint, "--episodes", "4",
                                                  "--obstacle-count", "30", "--db", small_db()});
  INFO(ckpt_own.output);
  CHECK(ckpt_own.exit_code == 0);
  CHECK_THAT(ckpt_own.output, !Catch::Contains("trained with"));
  const test::RunResult ckpt_other = test::run_cli({"eval", "--checkpoint", checkpoint, "--episodes", "4",
                                                    "--obstacle-max-speed", "1.2", "--db", small_db()});
  INFO(ckpt_other.output);
  CHECK(ckpt_other.exit_code == 0);
  CHECK_THAT(ckpt_other.output, Catch::Contains("checkpoint trained with 30 discs in a 16.0 m arena, played with 100 in 16.0 m "
                                                "(discs up to 1.20 m/s, trained up to 0.80)"));
}

TEST_CASE("an obstacle policy with the paper's sensor (sensor_lookahead []) is evaluated with it", "[cli][obstacles]") {
  const std::string dir = tiny_obstacle_run("paper_sensor", "sensor_lookahead=[]");
  for (const std::string& what : {std::string("--policy"), std::string("--checkpoint")}) {
    const std::string file = dir + (what == "--policy" ? "/policy.onnx" : "/checkpoint.pt");
    const test::RunResult r = test::run_cli({"eval", what, file, "--episodes", "4", "--db", small_db()});
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("success ratio"));
  }
}

TEST_CASE("experiment ablation takes config overrides for every run and names the scene", "[cli][obstacles]") {
  const std::string dir = test::scratch("ablation_set");
  const test::RunResult r = test::run_cli({"experiment", "ablation", "--steps", "128", "--seeds", "1", "--threads", "1",
                                           "--eval-episodes", "2", "--set", "obstacle_count=30", "--set", "num_envs=8",
                                           "--set", "rollout_steps=16", "--db", small_db(), "--out", dir});
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* v : {"ours", "no_hit_reward", "no_curriculum"}) {
    const std::string config = test::read_text(dir + "/" + v + "/seed1/config.json");
    CHECK_THAT(config, Catch::Contains("\"obstacle_count\": 30"));
  }
  CHECK_THAT(test::read_text(dir + "/results.md"), Catch::Contains("scene 30 discs in a 16.0 m arena"));
  CHECK_THAT(test::read_text(dir + "/results.md"), Catch::Contains("sensor planes: now, +0.5 s, +1 s, +1.5 s"));
  refused({"experiment", "ablation", "--steps", "128", "--set", "nope=1", "--out", dir + "-bad"}, "unknown key 'nope'");
}
