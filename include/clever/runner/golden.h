#pragma once
/// Golden trajectories: compare a run's trajectory.csv with a stored one within per-column
/// tolerances.
#include <map>
#include <string>
#include <vector>

namespace clever::runner {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

/// Reads a numeric CSV with a header line. Throws clever::InputError (file, line) on malformed
/// content.
CsvTable ReadCsv(const std::string& path);

struct Tolerances {
  double default_abs = 1e-6;
  std::map<std::string, double> per_column;
  [[nodiscard]] double For(const std::string& column) const;
};

struct ColumnChange {
  std::string column;
  double max_abs_diff = 0.0;
  double at_t = 0.0;
};

struct GoldenComparison {
  bool equal_within_tolerance = true;
  std::string first_divergence;  ///< "t = 3.25 s, column base_x: golden 1.2, run 1.3 (|diff| 0.1 >
                                 ///< tol 1e-06)"
  std::vector<ColumnChange> changes;  ///< every column that differs at all, largest first
  std::vector<std::string> messages;  ///< structural differences (row count, missing columns)
};

GoldenComparison CompareTrajectories(const CsvTable& golden, const CsvTable& run,
                                     const Tolerances& tol);

}  // namespace clever::runner
