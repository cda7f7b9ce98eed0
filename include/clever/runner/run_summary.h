#pragma once
/// summary.json of a run: the scenario, the outcome, timing, metrics, expectations and warnings.
#include <string>

#include "clever/runner/runner.h"

namespace clever::runner {

/// The summary as JSON text (2-space indented, newline-terminated).
std::string SummaryJson(const scenario::Scenario& s, const RunResult& result);

/// Writes `dir`/summary.json atomically.
void WriteSummary(const std::string& dir, const scenario::Scenario& s, const RunResult& result);

}  // namespace clever::runner
