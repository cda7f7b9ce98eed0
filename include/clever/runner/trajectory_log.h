#pragma once
/// trajectory.csv: one row per logged tick, with the documented columns in a fixed order. Numbers
/// are written in the shortest form that reads back to the same double, so equal runs give
/// byte-identical files.
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "clever/core/file_io.h"

namespace clever::runner {

/// The columns, in file order (see scenarios/README.md for frames and units).
const std::vector<std::string>& TrajectoryColumns();

/// A row of values in TrajectoryColumns() order, filled by name through Set().
class TrajectoryRow {
 public:
  TrajectoryRow();
  void Set(int column, double value) { values_[static_cast<std::size_t>(column)] = value; }
  [[nodiscard]] double Get(int column) const { return values_[static_cast<std::size_t>(column)]; }
  [[nodiscard]] const std::vector<double>& values() const { return values_; }
  void Clear();

 private:
  std::vector<double> values_;
};

/// Column index by name; throws std::out_of_range for an unknown name (a programming error).
int Column(const std::string& name);

/// Writes to `path`.tmp and renames to `path` on Finish(); removes the temporary file when
/// destroyed unfinished.
class TrajectoryWriter {
 public:
  explicit TrajectoryWriter(std::string path);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  void Write(const TrajectoryRow& row);
  /// Closes and renames to the final name (or `final_path` if given, e.g. for a failed run's
  /// partial file).
  void Finish(const std::string& final_path = "");
  /// Finish() in two halves: writes what is pending and closes (std::runtime_error on a write
  /// error, the temporary left for the destructor to remove) ...
  void Close();
  /// ... then renames the temporary to `final_path` (or the path given at construction).
  void Commit(const std::string& final_path = "");

 private:
  std::string path_, tmp_path_;
  std::ofstream out_;
  std::string line_;
  /// Rows not yet written, passed to the file in blocks of about kBlockBytes.
  std::string pending_;
  static constexpr std::size_t kBlockBytes = 1 << 16;
  bool finished_ = false;
};

/// Appends the shortest round-trip text of `x` to `out`.
void AppendNumber(std::string& out, double x);

/// Whole small files (summary, resolved scenario) are written by clever::WriteFileAtomically
/// (core/file_io.h).

}  // namespace clever::runner
