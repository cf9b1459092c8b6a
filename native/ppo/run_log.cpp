#include "native/ppo/run_log.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace mmrl::ppo {
namespace {

std::string csv_line(const IterationStats& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d,%lld,%.4f,%.5f,%.5f,%.3f,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.5f,%.6g,%d,%d,%.6g,%.6g",
                s.iteration, static_cast<long long>(s.steps), s.wall_seconds, s.mean_return, s.success_ratio,
                s.mean_length, s.episodes, s.policy_loss, s.value_loss, s.entropy, s.approx_kl, s.clip_fraction,
                s.explained_variance, s.learning_rate, s.level, s.invalid_actions, s.bc_loss, s.bc_weight);
  return buf;
}

}  // namespace

const char* RunLog::csv_header() {
  return "iteration,steps,wall_seconds,mean_return,success_ratio,episode_length,episodes,policy_loss,value_loss,"
         "entropy,approx_kl,clip_fraction,explained_variance,learning_rate,level,invalid_actions,bc_loss,bc_weight";
}

std::string to_json_line(const IterationStats& s) {
  nlohmann::json j = {{"iteration", s.iteration},         {"steps", s.steps},
                      {"wall_seconds", s.wall_seconds},   {"mean_return", s.mean_return},
                      {"success_ratio", s.success_ratio}, {"episode_length", s.mean_length},
                      {"episodes", s.episodes},           {"policy_loss", s.policy_loss},
                      {"value_loss", s.value_loss},       {"entropy", s.entropy},
                      {"approx_kl", s.approx_kl},         {"clip_fraction", s.clip_fraction},
                      {"explained_variance", s.explained_variance}, {"learning_rate", s.learning_rate},
                      {"level", s.level},                 {"invalid_actions", s.invalid_actions},
                      {"rollout_seconds", s.rollout_seconds}, {"update_seconds", s.update_seconds},
                      {"bc_loss", s.bc_loss},             {"bc_weight", s.bc_weight},
                      {"teacher_seconds", s.teacher_seconds}};
  return j.dump();
}

namespace {

// A record the trainer wrote whole: csv rows have every column, jsonl rows parse. A kill can tear the
// last line; such a line is dropped, never half-kept.
bool whole_csv_row(const std::string& line, int* iteration) {
  size_t commas = 0;
  for (char ch : line) commas += ch == ',';
  static const size_t columns = [] {
    size_t n = 1;
    for (const char* p = RunLog::csv_header(); *p; ++p) n += *p == ',';
    return n;
  }();
  if (line.empty() || commas + 1 != columns) return false;
  char* end = nullptr;
  const long it = std::strtol(line.c_str(), &end, 10);
  if (end == line.c_str() || *end != ',') return false;
  *iteration = static_cast<int>(it);
  return true;
}

bool whole_json_row(const std::string& line, int* iteration) {
  try {
    *iteration = nlohmann::json::parse(line).at("iteration").get<int>();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::string kept_records(const std::string& path, int keep_iterations, bool csv) {
  std::ifstream in(path);
  std::string line, out = csv ? std::string(RunLog::csv_header()) + "\n" : std::string();
  if (csv) std::getline(in, line);  // header
  while (std::getline(in, line)) {
    int it = 0;
    if ((csv ? whole_csv_row(line, &it) : whole_json_row(line, &it)) && it <= keep_iterations) out += line + "\n";
  }
  return out;
}

}  // namespace

RunLog::RunLog(const std::string& run_dir, int keep_iterations) {
  const std::string csv_path = run_dir + "/log.csv", jsonl_path = run_dir + "/log.jsonl";
  // Rows are in iteration order; a resume keeps those the checkpoint covers. The kept rows replace the
  // files atomically: a kill during this rewrite leaves the old files, never truncated ones.
  const std::string csv = keep_iterations >= 0 ? kept_records(csv_path, keep_iterations, true)
                                               : std::string(csv_header()) + "\n";
  const std::string jsonl = keep_iterations >= 0 ? kept_records(jsonl_path, keep_iterations, false) : std::string();
  io::write_file_atomic(csv_path, csv);
  io::write_file_atomic(jsonl_path, jsonl);
  csv_ = io::AppendFile(csv_path);
  jsonl_ = io::AppendFile(jsonl_path);
}

void RunLog::append(const IterationStats& s) {
  csv_.append(csv_line(s) + "\n");
  jsonl_.append(to_json_line(s) + "\n");
}

}  // namespace mmrl::ppo
