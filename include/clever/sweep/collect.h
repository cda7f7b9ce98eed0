#pragma once
/// Collecting a sweep directory into one table: parameters, metrics, pass/fail and wall time per
/// variant, as DIR/results.csv and DIR/results.json. Works on any directory a plan was written to,
/// whichever engine ran the variants (local, Slurm, GNU parallel).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clever::sweep {

struct CollectedRow {
  std::string variant;
  std::vector<std::string> parameters;  ///< in SweepTable::parameters order
  int repeat = 0;
  bool finished = false;  ///< summary.json present
  bool complete = false;
  bool passed = false;
  std::string failure;
  std::vector<std::optional<double>> metrics;  ///< in SweepTable::metrics order
  double wall_time_s = 0;
};

struct SweepTable {
  std::string name;
  std::vector<std::string> parameters;
  std::vector<std::string> metrics;
  std::vector<CollectedRow> rows;
  int unreadable = 0;  ///< variants whose summary.json did not read (counted as not finished)

  [[nodiscard]] int CountIncomplete() const;
};

/// Reads DIR/sweep.json and every variant's variant.json and summary.json. Metrics: the sweep's
/// list, or every metric found when it is empty. Throws InputError when DIR holds no sweep.
SweepTable CollectSweep(const std::string& dir);

/// CSV: variant, the parameters, repeat, finished, complete, passed, the metrics, wall_time_s (the
/// last column, the only one that differs between identical runs). Numbers in shortest round-trip
/// form; an absent metric is an empty cell.
std::string ToCsv(const SweepTable& t);
std::string ToJson(const SweepTable& t);

/// Writes DIR/results.csv and DIR/results.json (each by rename).
void WriteResults(const std::string& dir, const SweepTable& t);

}  // namespace clever::sweep
