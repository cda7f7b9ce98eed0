#pragma once
// One updating status line of a running scenario on a terminal: simulated time, real-time factor
// and the time left. Nothing at all when standard output is not a terminal.
#include <chrono>
#include <string>

namespace clever::cli {

class ProgressLine {
 public:
  /// Shown only when `enabled` and standard output is a terminal.
  explicit ProgressLine(bool enabled);
  ~ProgressLine();  ///< clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// At most five redraws a second, whatever the call rate.
  void Update(double t_s, double duration_s);
  /// Clears the line (before anything else is printed).
  void Clear();
  [[nodiscard]] bool shown() const { return shown_; }

 private:
  bool enabled_ = false;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace clever::cli
