#pragma once
/// A scenario's `expect:` list judged against a run's metrics.
#include <map>
#include <string>
#include <vector>

#include "clever/scenario/scenario.h"

namespace clever::runner {

struct ExpectationResult {
  scenario::Expectation expectation;
  double value = 0.0;
  bool found = false;  ///< the metric exists
  bool passed = false;
};

/// Compares metrics with the scenario's expectations; a missing metric fails its expectation.
std::vector<ExpectationResult> EvaluateExpectations(
    const std::vector<scenario::Expectation>& expect, const std::map<std::string, double>& metrics);

}  // namespace clever::runner
