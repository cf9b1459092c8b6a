#pragma once
// Per-iteration training log of a run directory: log.csv (for gnuplot) and log.jsonl
// (one JSON object per line). On resume, lines past the checkpoint's iteration (and a line torn by
// a kill) are dropped; each record is appended with one write.
#include <string>

#include "native/ppo/trainer.h"
#include "shared/io/atomic_file.h"

namespace mmrl::ppo {

class RunLog {
 public:
  // keep_iterations < 0: start fresh; otherwise keep the first records up to that iteration.
  RunLog(const std::string& run_dir, int keep_iterations);
  void append(const IterationStats& s);

  static const char* csv_header();

 private:
  io::AppendFile csv_, jsonl_;
};

std::string to_json_line(const IterationStats& s);

}  // namespace mmrl::ppo
