#include "clever/runner/run_summary.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "clever/core/file_io.h"
#include "clever/runner/trajectory_log.h"
#include "clever/scenario/scenario_fields.h"

namespace clever::runner {

std::string SummaryJson(const scenario::Scenario& s, const RunResult& result) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.source_file;
  j["model"] = s.model_path;
  j["seed"] = s.seed;
  j["complete"] = result.complete;
  j["passed"] = result.passed;
  j["failure"] = result.failure;
  j["sim_time_s"] = result.sim_time_s;
  j["wall_time_s"] = result.wall_time_s;
  j["real_time_factor"] = result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0;
  j["steps"] = result.steps;
  j["metrics"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : result.metrics) j["metrics"][k] = v;
  j["expectations"] = nlohmann::ordered_json::array();
  for (const auto& e : result.expectations) {
    nlohmann::ordered_json je;
    je["metric"] = e.expectation.metric;
    je["op"] = scenario::EnumToString(e.expectation.op);
    je["value"] = e.expectation.value;
    if (e.expectation.op == scenario::CompareOp::kNear) je["tolerance"] = e.expectation.tolerance;
    je["measured"] = e.found ? nlohmann::ordered_json(e.value) : nlohmann::ordered_json(nullptr);
    je["passed"] = e.passed;
    if (!e.found) je["error"] = "no such metric";
    j["expectations"].push_back(je);
  }
  if (!result.skipped_expectations.empty()) {
    j["skipped_expectations"] = nlohmann::ordered_json::array();
    for (const auto& e : result.skipped_expectations) {
      nlohmann::ordered_json je;
      je["metric"] = e.metric;
      je["op"] = scenario::EnumToString(e.op);
      je["value"] = e.value;
      if (e.op == scenario::CompareOp::kNear) je["tolerance"] = e.tolerance;
      j["skipped_expectations"].push_back(je);
    }
    j["skipped_reason"] = result.skipped_reason;
  }
  j["warnings"] = result.warnings;
  return j.dump(2) + "\n";
}

void WriteSummary(const std::string& dir, const scenario::Scenario& s, const RunResult& result) {
  WriteFileAtomically((std::filesystem::path(dir) / "summary.json").string(),
                      SummaryJson(s, result));
}

}  // namespace clever::runner
