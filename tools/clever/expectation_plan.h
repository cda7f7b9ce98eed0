#pragma once
// Which of a scenario's expectations `clever run` evaluates: all of them; none (--no-expect); or,
// on a run shortened by `--set duration_s=...`, only those whose verdict on the shortened run is
// the full run's verdict too. Those are bounds on quantities that only grow or only shrink as the
// run goes on: an upper bound (lt, le) on a running maximum, a path length or a count, a lower
// bound (gt, ge) on a running minimum. If such a bound fails on the first 20 s, it fails on the
// whole run. Every other expectation (a displacement, a final error, a calibration result, a
// lower bound on a maximum) is skipped and reported as needing the full run.
#include <string>
#include <vector>

#include "clever/scenario/scenario.h"

namespace clever::cli {

struct ExpectationPlan {
  std::vector<scenario::Expectation> skipped;  ///< taken out of the scenario, not evaluated
  std::string reason;  ///< why they were skipped ("" when none were): for the run's summary
};

/// How a metric changes as a run goes on: kGrows (a running maximum, a path length, a count of
/// events), kShrinks (a running minimum), kAny (an end value, a displacement, a calibration
/// result). Unknown names are kAny.
enum class MetricTrend { kGrows, kShrinks, kAny };
MetricTrend TrendOf(const std::string& metric);

/// True when `e`'s verdict on any shortened run is the full run's: an upper bound on a kGrows
/// metric, or a lower bound on a kShrinks one.
bool HoldsOnAnyPrefix(const scenario::Expectation& e);

/// Removes from `s->expect` what is not evaluated and returns it with the reason. `no_expect`:
/// everything. Otherwise, when `sets` shorten `duration_s` below the file's own (loaded again
/// from `file` without the sets) and do not replace `expect`, every expectation for which
/// HoldsOnAnyPrefix is false.
ExpectationPlan PlanExpectations(const std::string& file, const std::vector<std::string>& sets,
                                 bool no_expect, scenario::Scenario* s);

}  // namespace clever::cli
