#pragma once
// What `clever run` and `clever check` print about a run: the summary line (numbers to three
// significant digits, with units), each expectation, the skipped ones, warnings; the verdict
// (PASSED/FAILED) is printed separately, after everything else the command prints.
#include <ostream>
#include <string>

#include "clever/runner/runner.h"
#include "clever/scenario/scenario.h"
#include "expectation_plan.h"

namespace clever::cli {

/// The summary line, the expectations (measured value, ok/FAILED), those in `plan.skipped` with
/// `plan.reason`, the warnings and where the outputs are (`out_dir`, when not empty).
void PrintRunResult(const scenario::Scenario& s, const runner::RunResult& r,
                    const ExpectationPlan& plan, const std::string& out_dir, std::ostream& out);

/// "PASSED" for exit code 0, else "FAILED", on a line of its own.
void PrintVerdict(int exit_code, std::ostream& out);

}  // namespace clever::cli
