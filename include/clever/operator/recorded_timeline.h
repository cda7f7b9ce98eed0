#pragma once
/// An operator timeline file: the wrench a hand applied at the TCP over time, as `clever view`
/// records a person's mouse drag, replayed by a `recorded` operator segment.
///
/// CSV, one header line `t_s,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm`, then one row per change: the force
/// in W (N) and the moment in W about the TCP (N m) applied from physics tick round(t_s / dt) on,
/// held (zero-order) until the next row's tick; lines starting with '#' are comments. Times are
/// strictly increasing after rounding to ticks. The writer prints 17 significant digits, so a
/// replay gives back the recorded doubles exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "clever/core/types.h"

namespace clever::op {

/// The latest time a row may have: scenario::kMaxTimeMagnitude_s, the bound of every time of a
/// scenario, so that its tick fits an int64 (core/ticks.h).
inline constexpr double kMaxRecordedTime_s = 1e6;

/// The header line of the file (without its newline).
inline constexpr const char* kRecordedTimelineHeader = "t_s,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm";

struct RecordedRow {
  double t_s = 0.0;
  Wrench wrench_W;  ///< force in W, moment in W about the TCP
  int line = 0;     ///< the row's line in its file (0: not read from a file)
};

/// The rows of a timeline file, in file order.
struct RecordedTimeline {
  std::string file;  ///< where it was read from (for messages)
  std::vector<RecordedRow> rows;
};

/// Reads `path` with clever::ReadFileBounded. Throws clever::InputError naming the file, line and
/// column (the 1-based field) for a missing or wrong header, a row without 7 fields, a field that
/// is not a finite number, a negative time or one above kMaxRecordedTime_s, or a time not after
/// the previous row's.
RecordedTimeline ReadRecordedTimeline(const std::string& path);
/// Parses `text` as the content of file `path` (the same checks).
RecordedTimeline ParseRecordedTimeline(const std::string& text, const std::string& path);

/// The file's text for `rows` (header, 17 significant digits).
std::string FormatRecordedTimeline(const std::vector<RecordedRow>& rows,
                                   const std::string& comment = "");

/// Collects the wrench of every physics tick and keeps a row only where it changes (and the
/// first one), so that a replay at the same tick period gives back every tick's wrench.
class TimelineRecorder {
 public:
  explicit TimelineRecorder(double dt_s);
  /// The wrench applied on `tick`; ticks must increase (a repeated or earlier tick throws
  /// std::logic_error).
  void Add(std::int64_t tick, const Wrench& wrench_W);
  [[nodiscard]] const std::vector<RecordedRow>& rows() const { return rows_; }
  /// The last tick added (-1 before the first).
  [[nodiscard]] std::int64_t last_tick() const { return last_tick_; }

 private:
  double dt_s_;
  std::int64_t last_tick_ = -1;
  std::vector<RecordedRow> rows_;
};

}  // namespace clever::op
