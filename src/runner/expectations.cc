#include "clever/runner/expectations.h"

#include <cmath>

namespace clever::runner {

std::vector<ExpectationResult> EvaluateExpectations(
    const std::vector<scenario::Expectation>& expect,
    const std::map<std::string, double>& metrics) {
  std::vector<ExpectationResult> out;
  for (const auto& e : expect) {
    ExpectationResult r;
    r.expectation = e;
    const auto it = metrics.find(e.metric);
    r.found = it != metrics.end();
    if (r.found) {
      r.value = it->second;
      switch (e.op) {
        case scenario::CompareOp::kLess:
          r.passed = r.value < e.value;
          break;
        case scenario::CompareOp::kLessEqual:
          r.passed = r.value <= e.value;
          break;
        case scenario::CompareOp::kGreater:
          r.passed = r.value > e.value;
          break;
        case scenario::CompareOp::kGreaterEqual:
          r.passed = r.value >= e.value;
          break;
        case scenario::CompareOp::kNear:
          r.passed = std::abs(r.value - e.value) <= e.tolerance;
          break;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace clever::runner
