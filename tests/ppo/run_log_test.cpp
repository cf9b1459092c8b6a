// The run log on resume: records the checkpoint covers are kept, later ones and a record torn by a kill
// are dropped, and the files are replaced whole (io::write_file_atomic), never truncated in place.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "native/ppo/run_info.h"
#include "native/ppo/run_log.h"

using namespace mmrl;
namespace fs = std::filesystem;

namespace {

std::string read(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

ppo::IterationStats stats(int it) {
  ppo::IterationStats s;
  s.iteration = it;
  s.steps = 100 * it;
  s.mean_return = 0.5 * it;
  return s;
}

std::string fresh_dir(const char* name) {
  const fs::path d = fs::current_path() / "run_log_scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

}  // namespace

TEST_CASE("a resumed log keeps the records its checkpoint covers and drops torn ones", "[ppo][log]") {
  const std::string dir = fresh_dir("resume");
  {
    ppo::RunLog log(dir, -1);
    for (int it = 1; it <= 5; ++it) log.append(stats(it));
  }
  REQUIRE(lines(read(dir + "/log.csv")) == 6);
  REQUIRE(lines(read(dir + "/log.jsonl")) == 5);
  // A kill tears the last record of each file (here iteration 6, cut at "6" and at "{\"iteration\":6").
  std::ofstream(dir + "/log.csv", std::ios::app) << "6";
  std::ofstream(dir + "/log.jsonl", std::ios::app) << "{\"iteration\":6";
  {
    ppo::RunLog log(dir, 3);  // the checkpoint is at iteration 3
    const std::string csv = read(dir + "/log.csv"), jsonl = read(dir + "/log.jsonl");
    CHECK(lines(csv) == 4);
    CHECK(lines(jsonl) == 3);
    CHECK(csv.rfind(ppo::RunLog::csv_header(), 0) == 0);
    CHECK(csv.find("\n4,") == std::string::npos);
    CHECK(jsonl.find("\"iteration\":3") != std::string::npos);
    CHECK(jsonl.find("\"iteration\":4") == std::string::npos);
    log.append(stats(4));
  }
  CHECK(lines(read(dir + "/log.csv")) == 5);
  CHECK(lines(read(dir + "/log.jsonl")) == 4);
  // A torn row whose first field reads as an early iteration ("1" of "12,...") is not kept either.
  std::ofstream(dir + "/log.csv", std::ios::app) << "1";
  {
    ppo::RunLog again(dir, 4);
    CHECK(lines(read(dir + "/log.csv")) == 5);
    CHECK_FALSE(fs::exists(dir + "/log.csv.tmp"));
  }
  // Nor one torn after a few of its fields ("2,0.5,7" of a longer row): an early iteration, but not whole.
  std::ofstream(dir + "/log.csv", std::ios::app) << "2,0.5,7";
  ppo::RunLog third(dir, 4);
  const std::string csv = read(dir + "/log.csv");
  CHECK(lines(csv) == 5);
  CHECK(csv.find("2,0.5,7") == std::string::npos);
}

TEST_CASE("run.json is replaced whole and read back, and a damaged one is named", "[ppo][log]") {
  const std::string dir = fresh_dir("run_info");
  ppo::RunInfo info{"plane", "db.mmrldb", 0x1234abcdull, "mmrl train --out x"};
  ppo::write_run_info(dir, info);
  const ppo::RunInfo back = ppo::read_run_info(dir);
  CHECK(back.env == "plane");
  CHECK(back.database_id == 0x1234abcdull);
  CHECK_FALSE(fs::exists(dir + "/run.json.tmp"));
  std::ofstream(dir + "/run.json", std::ios::trunc) << "";
  CHECK_THROWS_WITH(ppo::read_run_info(dir), Catch::Contains("run.json is malformed"));
  CHECK_THROWS_WITH(ppo::write_run_info("/proc/nope", info), Catch::Contains("cannot write /proc/nope/run.json"));
}
