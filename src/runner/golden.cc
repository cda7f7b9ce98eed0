#include "clever/runner/golden.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "clever/core/error.h"

namespace clever::runner {

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the CSV file (does it exist?)");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, "", "empty file: expected a header line");
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) t.columns.push_back(c);
  }
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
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
