#pragma once
/// One scenario run: the explicit loop of the testbed. Per physics tick: run the controllers that
/// are due (integer tick counts, never float time), write actuators and the operator's wrench,
/// mj_step, check stability, update the sensor models, log.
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

struct RunResult {
  bool complete = false;  ///< ran to the end without a stability failure
  bool passed = false;    ///< complete and every expectation held
  std::string failure;    ///< cause of an incomplete run, with its time
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long steps = 0;
  std::map<std::string, double> metrics;
  std::vector<ExpectationResult> expectations;
  std::vector<std::string> warnings;
};

struct RunOptions {
  std::string out_dir;  ///< where the outputs go; created if missing
  bool write_outputs = true;
  bool quiet = false;
};

/// Runs the scenario. Bad models or names throw clever::InputError before anything is written.
RunResult Run(const scenario::Scenario& s, const RunOptions& options);

/// Compares metrics with the scenario's expectations.
std::vector<ExpectationResult> EvaluateExpectations(
    const std::vector<scenario::Expectation>& expect, const std::map<std::string, double>& metrics);

}  // namespace clever::runner
