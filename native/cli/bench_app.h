#pragma once
// `mmrl bench`: the parent of every benchmark subcommand. Each cmd_bench_*.cpp gets it from here,
// whichever registers first creates it.
#include <CLI/CLI.hpp>

namespace mmrl::cli {

inline CLI::App* bench_app(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "bench") return sub;
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: print speed figures");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace mmrl::cli
