#include "clever/operator/recorded_timeline.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "clever/core/error.h"
#include "clever/core/file_io.h"

namespace clever::op {
namespace {

constexpr int kFields = 7;

/// Splits one line at commas (no quoting: the file holds numbers only).
std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (const char ch : line) {
    if (ch == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += ch;
    }
  }
  fields.push_back(field);
  return fields;
}

std::string Trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void Fail(const std::string& path, int line, int column, const std::string& what) {
  throw InputError(path, line, "", "column " + std::to_string(column) + ": " + what);
}

double ParseField(const std::string& text, const std::string& path, int line, int column) {
  const std::string t = Trimmed(text);
  if (t.empty()) Fail(path, line, column, "empty field, expected a number");
  char* end = nullptr;
  // strtod's ERANGE is not looked at: a number too large for a double reads as infinite (refused
  // below), one too small reads as the nearest double, a subnormal or zero (as the writer's 17
  // digits of a subnormal must read back; glibc flags those with ERANGE too).
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v))
    Fail(path, line, column, "'" + t + "' is not a finite number");
  return v;
}

std::string Format17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

RecordedTimeline ParseRecordedTimeline(const std::string& text, const std::string& path) {
  RecordedTimeline out;
  out.file = path;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool header_seen = false;
  while (std::getline(in, raw)) {
    ++line;
    const std::string l = Trimmed(raw);
    if (l.empty() || l[0] == '#') continue;
    if (!header_seen) {
      if (l != kRecordedTimelineHeader) {
        Fail(path, line, 1,
             "expected the header '" + std::string(kRecordedTimelineHeader) + "', got '" + l + "'");
      }
      header_seen = true;
      continue;
    }
    const std::vector<std::string> fields = SplitFields(l);
    if (static_cast<int>(fields.size()) != kFields) {
      Fail(path, line, std::min(static_cast<int>(fields.size()), kFields + 1),
           "expected 7 fields (t_s and 6 wrench components), got " + std::to_string(fields.size()));
    }
    RecordedRow row;
    row.line = line;
    double v[kFields];
    for (int i = 0; i < kFields; ++i)
      v[i] = ParseField(fields[static_cast<std::size_t>(i)], path, line, i + 1);
    row.t_s = v[0];
    if (row.t_s < 0) Fail(path, line, 1, "negative time " + Trimmed(fields[0]));
    if (row.t_s > kMaxRecordedTime_s) {
      Fail(path, line, 1,
           "time " + Trimmed(fields[0]) + " s is beyond the " + Format17(kMaxRecordedTime_s) +
               " s every scenario time is bounded to");
    }
    if (!out.rows.empty() && !(row.t_s > out.rows.back().t_s)) {
      Fail(path, line, 1,
           "time " + Trimmed(fields[0]) + " s is not after the previous row's " +
               Format17(out.rows.back().t_s) + " s");
    }
    row.wrench_W.force_N = {v[1], v[2], v[3]};
    row.wrench_W.torque_Nm = {v[4], v[5], v[6]};
    out.rows.push_back(row);
  }
  if (!header_seen) Fail(path, line == 0 ? 1 : line, 1, "no header line (empty file)");
  return out;
}

RecordedTimeline ReadRecordedTimeline(const std::string& path) {
  return ParseRecordedTimeline(ReadFileBounded(path, kMaxTextInputBytes), path);
}

std::string FormatRecordedTimeline(const std::vector<RecordedRow>& rows,
                                   const std::string& comment) {
  std::string s;
  if (!comment.empty()) s += "# " + comment + "\n";
  s += kRecordedTimelineHeader;
  s += '\n';
  for (const RecordedRow& r : rows) {
    s += Format17(r.t_s);
    for (int i = 0; i < 3; ++i) s += "," + Format17(r.wrench_W.force_N[i]);
    for (int i = 0; i < 3; ++i) s += "," + Format17(r.wrench_W.torque_Nm[i]);
    s += '\n';
  }
  return s;
}

TimelineRecorder::TimelineRecorder(double dt_s) : dt_s_(dt_s) {
  if (!(dt_s > 0)) throw std::logic_error("TimelineRecorder: dt_s must be > 0");
}

void TimelineRecorder::Add(std::int64_t tick, const Wrench& wrench_W) {
  if (tick <= last_tick_) {
    throw std::logic_error("TimelineRecorder: tick " + std::to_string(tick) +
                           " is not after the last one, " + std::to_string(last_tick_));
  }
  last_tick_ = tick;
  if (!rows_.empty() && rows_.back().wrench_W.force_N == wrench_W.force_N &&
      rows_.back().wrench_W.torque_Nm == wrench_W.torque_Nm) {
    return;
  }
  rows_.push_back({static_cast<double>(tick) * dt_s_, wrench_W});
}

}  // namespace clever::op
