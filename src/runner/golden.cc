#include "clever/runner/golden.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "clever/core/error.h"

namespace clever::runner {

namespace {

// A trajectory of hours at 1 kHz stays below this; anything larger is not one of ours.
constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t{4} << 30;

// Windows line ends: the '\r' before '\n' is not part of the last value.
void DropCarriageReturn(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

}  // namespace

CsvTable ReadCsv(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw InputError(path, 0, "", "cannot open the CSV file (does it exist?)");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(path, 0, "", "not a regular file (expected a CSV file)");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxCsvBytes) {
    throw InputError(path, 0, "",
                     "larger than " + std::to_string(kMaxCsvBytes >> 30) +
                         " GiB (expected a CSV "
                         "trajectory)");
  }
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the CSV file (does it exist?)");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, "", "empty file: expected a header line");
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
  DropCarriageReturn(line);
  {
    std::stringstream ss(line);
    std::map<std::string, std::size_t> position;
    for (std::string c; std::getline(ss, c, ',');) {
      const auto [it, first] = position.emplace(c, t.columns.size() + 1);
      if (!first) {
        throw InputError(path, 1, c,
                         "column given twice (columns " + std::to_string(it->second) + " and " +
                             std::to_string(t.columns.size() + 1) + ")");
      }
      t.columns.push_back(c);
    }
  }
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    DropCarriageReturn(line);
    if (line.empty()) continue;
    std::vector<double> row;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0;
      const auto r = std::from_chars(p, comma, v);
      if (r.ec != std::errc() || r.ptr != comma) {
        throw InputError(path, lineno, "",
                         "column " + std::to_string(row.size() + 1) + " is not a number");
      }
      row.push_back(v);
      p = comma + 1;
    }
    if (row.size() != t.columns.size()) {
      throw InputError(path, lineno, "",
                       "expected " + std::to_string(t.columns.size()) + " values, got " +
                           std::to_string(row.size()));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

double Tolerances::For(const std::string& column) const {
  const auto it = per_column.find(column);
  return it == per_column.end() ? default_abs : it->second;
}

GoldenComparison CompareTrajectories(const CsvTable& golden, const CsvTable& run,
                                     const Tolerances& tol) {
  GoldenComparison c;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // golden index, run index
  for (std::size_t i = 0; i < golden.columns.size(); ++i) {
    const auto it = std::find(run.columns.begin(), run.columns.end(), golden.columns[i]);
    if (it == run.columns.end()) {
      c.messages.push_back("column " + golden.columns[i] +
                           " is in the golden file but not in the run");
      c.equal_within_tolerance = false;
    } else {
      pairs.emplace_back(i, static_cast<std::size_t>(it - run.columns.begin()));
    }
  }
  // A golden file that lacks some of the run's columns checks only part of it: that is not a
  // match (`--update` writes a complete one).
  for (const std::string& column : run.columns) {
    if (std::find(golden.columns.begin(), golden.columns.end(), column) == golden.columns.end()) {
      c.messages.push_back("column " + column + " is in the run but not in the golden file");
      c.equal_within_tolerance = false;
    }
  }
  const std::size_t t_col = 0;
  if (golden.rows.size() != run.rows.size()) {
    c.messages.push_back("the golden file has " + std::to_string(golden.rows.size()) +
                         " rows, the run " + std::to_string(run.rows.size()));
    c.equal_within_tolerance = false;
  }
  const std::size_t n = std::min(golden.rows.size(), run.rows.size());
  std::map<std::string, ColumnChange> changes;
  for (std::size_t r = 0; r < n; ++r) {
    for (const auto& [gi, ri] : pairs) {
      const double a = golden.rows[r][gi], b = run.rows[r][ri];
      const double d = std::abs(a - b);
      const std::string& name = golden.columns[gi];
      if (d > 0 || (std::isnan(a) != std::isnan(b))) {
        auto& ch = changes[name];
        ch.column = name;
        if (d > ch.max_abs_diff) {
          ch.max_abs_diff = d;
          ch.at_t = golden.rows[r][t_col];
        }
      }
      if (!(d <= tol.For(name)) && c.first_divergence.empty()) {
        std::ostringstream s;
        s << "t = " << golden.rows[r][t_col] << " s, column " << name << ": golden " << a
          << ", run " << b << " (|diff| " << d << " > tol " << tol.For(name) << ")";
        c.first_divergence = s.str();
        c.equal_within_tolerance = false;
      }
    }
  }
  for (auto& [k, v] : changes) c.changes.push_back(v);
  std::sort(c.changes.begin(), c.changes.end(), [](const ColumnChange& x, const ColumnChange& y) {
    return x.max_abs_diff > y.max_abs_diff;
  });
  return c;
}

}  // namespace clever::runner
