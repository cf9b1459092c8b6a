// `mmrl plot`: PNG + SVG curves of one or more runs (gnuplot script written next to them).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "native/cli/commands.h"
#include "native/ppo/plot_script.h"
#include "shared/io/atomic_file.h"

namespace {

namespace fs = std::filesystem;

struct PlotArgs { std::vector<std::string> runs; std::string out; };

void run_plot(const PlotArgs& a) {
  std::vector<mmrl::ppo::PlotRun> runs;
  std::string task;  // named in the heading when every run's config.json agrees on it
  for (const auto& r : a.runs) {
    const std::string csv = r + "/log.csv";
    if (!fs::exists(csv)) throw std::runtime_error("plot: " + r + " has no log.csv");
    std::string env;
    std::ifstream config(r + "/config.json");
    if (config) {
      const nlohmann::json j = nlohmann::json::parse(config, nullptr, false);
      if (j.is_object() && j.contains("env") && j["env"].is_string()) env = j["env"].get<std::string>();
    }
    task = runs.empty() ? env : (task == env ? task : "");
    runs.push_back({fs::absolute(csv).string(), fs::path(r).lexically_normal().filename().string()});
  }
  const fs::path out = a.out.empty() ? fs::path(a.runs[0]) : fs::path(a.out);
  fs::create_directories(out);
  const std::string png = fs::absolute(out / "curves.png").string(), svg = fs::absolute(out / "curves.svg").string();
  const std::string script = (out / "curves.gp").string();
  mmrl::io::write_file_atomic(script, mmrl::ppo::curves_script(runs, png, svg, task));
  const std::string cmd = "gnuplot '" + script + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("plot: gnuplot failed on " + script);
  std::printf("wrote %s and %s (script %s)\n", png.c_str(), svg.c_str(), script.c_str());
}

mmrl::cli::Registrar reg("plot", [](CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "Plot return and success ratio against steps and wall time (gnuplot)");
  cmd->add_option("--run", a->runs, "run directory (repeat to compare runs)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "output directory (default: the first run)");
  cmd->callback([a] { run_plot(*a); });
});

}  // namespace
