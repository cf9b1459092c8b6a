// Files written atomically: the old content or the new one, never a mix; every failure named.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "shared/io/atomic_file.h"

using namespace mmrl;
namespace fs = std::filesystem;

namespace {

std::string read(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fresh_dir(const char* name) {
  const fs::path d = fs::current_path() / "io_scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

}  // namespace

TEST_CASE("write_file_atomic replaces a file and leaves no temporary", "[io]") {
  const std::string dir = fresh_dir("replace"), path = dir + "/a.json";
  io::write_file_atomic(path, "first");
  CHECK(read(path) == "first");
  io::write_file_atomic(path, std::string(100000, 'x'));
  CHECK(read(path) == std::string(100000, 'x'));
  io::write_file_atomic(path, "");
  CHECK(read(path).empty());
  CHECK(fs::exists(path));
  CHECK_FALSE(fs::exists(path + ".tmp"));
}

TEST_CASE("an unwritable path is an error naming it, and the old file stays", "[io]") {
  CHECK_THROWS_WITH(io::write_file_atomic("/proc/nope/x.json", "x"), Catch::Contains("cannot write /proc/nope/x.json"));
  CHECK_THROWS_WITH(io::check_writable("/proc/nope/x.json"), Catch::Contains("/proc/nope"));
  CHECK_THROWS_WITH(io::check_writable("/nonexistent-folder/x"), Catch::Contains("is not writable"));
  const std::string dir = fresh_dir("readonly"), path = dir + "/keep.txt";
  io::write_file_atomic(path, "old");
  io::check_writable(path);
  // A folder in the way of the temporary: the write fails, the file keeps its content.
  fs::create_directories(path + ".tmp");
  CHECK_THROWS_WITH(io::write_file_atomic(path, "new"), Catch::Contains("cannot write " + path));
  CHECK(read(path) == "old");
}

TEST_CASE("a stale temporary is removed, appends grow the file record by record", "[io]") {
  const std::string dir = fresh_dir("append"), path = dir + "/log.csv";
  std::ofstream(path + ".tmp") << "half a checkpoint";
  CHECK(io::remove_stale_temporary(path));
  CHECK_FALSE(fs::exists(path + ".tmp"));
  CHECK_FALSE(io::remove_stale_temporary(path));
  {
    io::AppendFile f(path);
    f.append("a\n");
    f.append("b\n");
  }
  io::AppendFile g(path);
  g.append("c\n");
  CHECK(read(path) == "a\nb\nc\n");
  CHECK_THROWS_WITH(io::AppendFile("/proc/nope/log.csv"), Catch::Contains("cannot write /proc/nope/log.csv"));
}
