#include "native/ppo/run_info.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "shared/io/atomic_file.h"

namespace mmrl::ppo {

void write_run_info(const std::string& run_dir, const RunInfo& info) {
  const nlohmann::json j = {{"env", info.env},
                            {"db_file", info.db_file},
                            {"database_id", std::to_string(info.database_id)},
                            {"command_line", info.command_line}};
  io::write_file_atomic(run_dir + "/run.json", j.dump(2) + "\n");
}

RunInfo read_run_info(const std::string& run_dir) {
  const std::string path = run_dir + "/run.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(run_dir + " is not a training run (no run.json)");
  try {
    std::stringstream ss;
    ss << in.rdbuf();
    const auto j = nlohmann::json::parse(ss.str());
    RunInfo info;
    info.env = j.at("env").get<std::string>();
    info.db_file = j.at("db_file").get<std::string>();
    info.database_id = std::stoull(j.at("database_id").get<std::string>());
    info.command_line = j.at("command_line").get<std::string>();
    return info;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + " is malformed: " + e.what());
  }
}

}  // namespace mmrl::ppo
