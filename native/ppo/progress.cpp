#include "native/ppo/progress.h"

#include <string>
#include <unistd.h>

namespace mmrl::ppo {

Progress::Progress(int64_t total_steps, int64_t start_steps, std::FILE* out, double line_seconds)
    : total_(total_steps), start_(start_steps), out_(out), tty_(isatty(fileno(out)) != 0),
      line_seconds_(line_seconds), t0_(std::chrono::steady_clock::now()), last_print_(t0_) {}

std::string Progress::line(const IterationStats& s) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double sps = elapsed > 0 ? (s.steps - start_) / elapsed : 0.0;
  const double eta = sps > 0 ? (total_ - s.steps) / sps : 0.0;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%7lld/%lld steps  %6.0f steps/s  success %5.1f%%  return %7.2f  len %5.1f  %s%.0fs  ETA %.0fs",
                static_cast<long long>(s.steps), static_cast<long long>(total_), sps, 100 * s.success_ratio,
                s.mean_return, s.mean_length, s.level ? ("level " + std::to_string(s.level) + "  ").c_str() : "",
                s.wall_seconds, eta);
  return buf;
}

void Progress::update(const IterationStats& s) {
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    const int width = 24;
    const int filled = total_ > 0 ? static_cast<int>(width * std::min<double>(1.0, double(s.steps) / total_)) : width;
    std::fprintf(out_, "\r\033[K[%s%s] %s", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                 line(s).c_str());
    std::fflush(out_);
  } else if (std::chrono::duration<double>(now - last_print_).count() >= line_seconds_) {
    std::fprintf(out_, "%s\n", line(s).c_str());
    std::fflush(out_);
    last_print_ = now;
  }
}

void Progress::finish(const IterationStats& s) {
  if (tty_) std::fprintf(out_, "\r\033[K");
  std::fprintf(out_, "%s\n", line(s).c_str());
  std::fflush(out_);
}

}  // namespace mmrl::ppo
