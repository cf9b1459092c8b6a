#pragma once
// Training progress: a live bar on a terminal, plain periodic lines otherwise (logs, CI).
#include <chrono>
#include <cstdint>
#include <cstdio>

#include "native/ppo/trainer.h"

namespace mmrl::ppo {

class Progress {
 public:
  Progress(int64_t total_steps, int64_t start_steps, std::FILE* out = stderr, double line_seconds = 5.0);
  void update(const IterationStats& s);
  void finish(const IterationStats& s);

 private:
  std::string line(const IterationStats& s) const;
  int64_t total_, start_;
  std::FILE* out_;
  bool tty_;
  double line_seconds_;
  std::chrono::steady_clock::time_point t0_, last_print_;
  double wall0_ = -1;
};

}  // namespace mmrl::ppo
