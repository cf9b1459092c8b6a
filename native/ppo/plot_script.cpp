#include "native/ppo/plot_script.h"

#include <sstream>

namespace mmrl::ppo {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);  // gnuplot's single-quote escape
  return out + "'";
}

// One panel: column `y` of every run against column `x` (log.csv: 2 steps, 3 wall, 4 return, 5 success).
void panel(std::ostringstream& s, const std::vector<PlotRun>& runs, int x, int y, const char* xlabel,
           const char* ylabel, const char* title) {
  s << "set title '" << title << "'\nset xlabel '" << xlabel << "'\nset ylabel '" << ylabel << "'\n";
  s << (y == 5 ? "set yrange [0:1.05]\n" : "set autoscale y\n");
  s << "plot ";
  for (size_t i = 0; i < runs.size(); ++i)
    s << (i ? ", \\\n     " : "") << quoted(runs[i].csv) << " skip 1 using " << x << ":" << y
      << " with lines lw 2 title " << quoted(runs[i].title);
  s << "\n";
}

void body(std::ostringstream& s, const std::vector<PlotRun>& runs, const std::string& task) {
  s << "set multiplot layout 2,2 title " << quoted("PPO + motion matching" + (task.empty() ? "" : ": " + task + " task"))
    << "\n";
  panel(s, runs, 2, 4, "env steps", "mean episode return", "return vs steps");
  panel(s, runs, 3, 4, "wall time (s)", "mean episode return", "return vs wall time");
  panel(s, runs, 2, 5, "env steps", "success ratio", "success vs steps");
  panel(s, runs, 3, 5, "wall time (s)", "success ratio", "success vs wall time");
  s << "unset multiplot\n";
}

}  // namespace

std::string curves_script(const std::vector<PlotRun>& runs, const std::string& png_path, const std::string& svg_path,
                          const std::string& task) {
  std::ostringstream s;
  s << "# written by `mmrl plot`; run with: gnuplot <this file>\n"
       "set datafile separator ','\nset grid\nset key bottom right\n";
  s << "set terminal pngcairo size 1400,900 font 'Sans,11'\nset output " << quoted(png_path) << "\n";
  body(s, runs, task);
  s << "set terminal svg size 1400,900 dynamic font 'Sans,11'\nset output " << quoted(svg_path) << "\n";
  body(s, runs, task);
  s << "set output\n";
  return s.str();
}

}  // namespace mmrl::ppo
