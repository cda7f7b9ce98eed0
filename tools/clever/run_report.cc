#include "run_report.h"

#include "clever/core/number_format.h"
#include "clever/scenario/scenario_fields.h"

namespace clever::cli {
namespace {

void PrintExpectation(const scenario::Expectation& e, std::ostream& out) {
  out << "  expect " << e.metric << " " << scenario::EnumToString(e.op) << " "
      << FormatNumber(e.value);
  if (e.op == scenario::CompareOp::kNear) out << " +- " << FormatNumber(e.tolerance);
}

}  // namespace

void PrintRunResult(const scenario::Scenario& s, const runner::RunResult& r,
                    const ExpectationPlan& plan, const std::string& out_dir, std::ostream& out) {
  out << "scenario " << s.name << ": " << (r.complete ? "complete" : "FAILED") << ", " << r.steps
      << " steps, " << FormatQuantity(r.sim_time_s, "s") << " simulated in "
      << FormatQuantity(r.wall_time_s, "s") << " ("
      << FormatQuantity(r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0, "x")
      << " real time)\n";
  if (!r.complete) out << "  failure: " << r.failure << "\n";
  for (const auto& e : r.expectations) {
    PrintExpectation(e.expectation, out);
    if (e.found) {
      out << ": " << FormatNumber(e.value) << (e.passed ? "  ok" : "  FAILED") << "\n";
    } else {
      out << ": no such metric  FAILED\n";
    }
  }
  for (const auto& e : plan.skipped) {
    PrintExpectation(e, out);
    out << ": skipped\n";
  }
  if (!plan.skipped.empty()) {
    out << "  " << plan.skipped.size() << " expectation" << (plan.skipped.size() == 1 ? "" : "s")
        << " skipped: " << plan.reason << "\n";
  }
  for (const auto& w : r.warnings) out << "  warning: " << w << "\n";
  if (!out_dir.empty()) out << "  outputs in " << out_dir << "\n";
}

void PrintVerdict(int exit_code, std::ostream& out) {
  out << (exit_code == 0 ? "PASSED" : "FAILED") << "\n";
}

}  // namespace clever::cli
