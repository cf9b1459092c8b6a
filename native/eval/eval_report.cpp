#include "native/eval/eval_report.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace mmrl::eval {

std::string format_eval(const std::string& label, const EvalResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %d episodes\n"
                "  success ratio     %.3f (%d/%d)\n"
                "  time to target    mean %.3f s, std %.3f s, median %.3f s (successful episodes)\n"
                "  mean return       %.3f\n",
                label.c_str(), r.episodes, r.success_ratio, r.successes, r.episodes, r.time_mean, r.time_std,
                r.time_median, r.mean_return);
  std::string s = buf;
  if (r.collisions) s += "  collisions        " + std::to_string(r.collisions) + "\n";
  return s;
}

std::string eval_json(const std::string& label, const EvalResult& r) {
  nlohmann::json j = {{"controller", label},       {"episodes", r.episodes},
                      {"successes", r.successes},  {"success_ratio", r.success_ratio},
                      {"time_mean", r.time_mean},  {"time_std", r.time_std},
                      {"time_median", r.time_median}, {"mean_return", r.mean_return},
                      {"collisions", r.collisions}, {"eval_seconds", r.seconds}};
  return j.dump(2);
}

std::string format_eval_table(const std::string& la, const EvalResult& a, const std::string& lb, const EvalResult& b) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "| %-22s | %12s | %12s |\n|%s|%s|%s|\n"
                "| success ratio          | %12.3f | %12.3f |\n"
                "| time to target mean s  | %12.3f | %12.3f |\n"
                "| time to target std s   | %12.3f | %12.3f |\n"
                "| time to target median  | %12.3f | %12.3f |\n"
                "| mean return            | %12.3f | %12.3f |\n",
                "", la.c_str(), lb.c_str(), std::string(24, '-').c_str(), std::string(14, '-').c_str(),
                std::string(14, '-').c_str(), a.success_ratio, b.success_ratio, a.time_mean, b.time_mean, a.time_std,
                b.time_std, a.time_median, b.time_median, a.mean_return, b.mean_return);
  return buf;
}

std::string process_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), {}), out;
  for (char ch : all) out += ch == '\0' ? ' ' : ch;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace mmrl::eval
