#include "native/ppo/run_log.h"

#include <cstdio>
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

RunLog::RunLog(const std::string& run_dir, int keep_iterations) {
  const std::string csv_path = run_dir + "/log.csv", jsonl_path = run_dir + "/log.jsonl";
  std::vector<std::string> keep_csv, keep_jsonl;
  if (keep_iterations >= 0) {
    // Rows are in iteration order; keep those the checkpoint already covers.
    std::ifstream csv_in(csv_path), jsonl_in(jsonl_path);
    std::string line;
    std::getline(csv_in, line);  // header
    while (std::getline(csv_in, line)) {
      if (std::atoi(line.c_str()) <= keep_iterations && !line.empty()) keep_csv.push_back(line);
    }
    while (std::getline(jsonl_in, line)) {
      try {
        if (!line.empty() && nlohmann::json::parse(line).at("iteration").get<int>() <= keep_iterations)
          keep_jsonl.push_back(line);
      } catch (const std::exception&) {
        // a torn last line from an interrupted run: dropped
      }
    }
  }
  csv_.open(csv_path, std::ios::trunc);
  jsonl_.open(jsonl_path, std::ios::trunc);
  if (!csv_ || !jsonl_) throw std::runtime_error("cannot write logs in " + run_dir);
  csv_ << csv_header() << "\n";
  for (const auto& l : keep_csv) csv_ << l << "\n";
  for (const auto& l : keep_jsonl) jsonl_ << l << "\n";
  csv_.flush();
  jsonl_.flush();
}

void RunLog::append(const IterationStats& s) {
  csv_ << csv_line(s) << "\n";
  jsonl_ << to_json_line(s) << "\n";
  csv_.flush();
  jsonl_.flush();
}

}  // namespace mmrl::ppo
