#pragma once
// The gnuplot script behind `mmrl plot`: return and success ratio against env steps and
// against wall time (the paper's two views), for one run or several to compare.
#include <string>
#include <vector>

namespace mmrl::ppo {

struct PlotRun { std::string csv, title; };

// Writes png_path and svg_path when run through gnuplot; `task` names the runs' task in the heading
// (empty: no task named, e.g. runs of different tasks).
std::string curves_script(const std::vector<PlotRun>& runs, const std::string& png_path, const std::string& svg_path,
                          const std::string& task = "plane");

}  // namespace mmrl::ppo
