#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace clever::cli {

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled && isatty(STDOUT_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressLine::~ProgressLine() { Clear(); }

void ProgressLine::Update(double t_s, double duration_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  const double factor = wall_s > 0 ? t_s / wall_s : 0.0;
  const double eta_s = factor > 0 ? (duration_s - t_s) / factor : 0.0;
  std::printf("\r  t %.1f / %.1f s   %.3gx real time   %.0f s left   ", t_s, duration_s, factor,
              eta_s);
  std::fflush(stdout);
  shown_ = true;
}

void ProgressLine::Clear() {
  if (!shown_) return;
  std::printf("\r%*s\r", 72, "");
  std::fflush(stdout);
  shown_ = false;
}

}  // namespace clever::cli
