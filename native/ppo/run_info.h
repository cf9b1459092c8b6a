#pragma once
// runs/NAME/run.json: what a run was trained on and how it was started (export reads it back).
#include <cstdint>
#include <string>

namespace mmrl::ppo {

struct RunInfo {
  std::string env;
  std::string db_file;        // empty: the default synthesized database
  uint64_t database_id = 0;
  std::string command_line;
};

void write_run_info(const std::string& run_dir, const RunInfo& info);
RunInfo read_run_info(const std::string& run_dir);  // throws if missing or malformed

}  // namespace mmrl::ppo
