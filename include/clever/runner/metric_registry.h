#pragma once
/// Every summary metric a run can produce (summary.json's `metrics`, the names `expect:` may use):
/// its name, unit, meaning and when a run has it, in one place. The metrics table of
/// scenarios/README.md is generated from here (`clever metrics`, tools/update-scenario-docs), and
/// `expect:` names are checked against it before a run starts.
///
/// Whoever adds a metric to the runner adds it here; tests/runner/metric_registry_test.cc runs
/// scenarios and fails on a produced metric that is not registered (and on a registered one that
/// none of its runs produces).
#include <string>
#include <vector>

#include "clever/scenario/scenario.h"

namespace clever::runner {

/// When a run has a metric.
enum class MetricPresence {
  kAlways,           ///< every run
  kLead,             ///< the scenario has a `lead` operator segment
  kCalibration,      ///< `calibration.source: skill`, once the calibration solved
  kRecalibration,    ///< a `recalibrate` event, once a recalibration solved
  kRecalibrate,      ///< the scenario has a `recalibrate` event
  kOnline,           ///< `calibration.online: true`, once the estimator started
  kSideways,         ///< the scenario has a `sideways` operator segment
  kGrasp,            ///< the scenario names a `grasp.object_body`
  kHandover,         ///< `handover.enabled: true`
  kTeach,            ///< `teach.enabled: true`
  kTeachGui,         ///< `teach.enabled: true` with `teach.gui_waypoints`
  kReplay,           ///< `replay.enabled: true`
  kReplayTruth,      ///< `replay.truth_body` named
  kReplayContainer,  ///< `replay.container_body` named
};

struct MetricInfo {
  std::string name;
  /// SI unit as the name's suffix says it; `count` for counts, `0/1` for flags, `1` for pure
  /// numbers.
  std::string unit;
  std::string doc;  ///< one line: what is measured, where, and when
  MetricPresence presence = MetricPresence::kAlways;
};

/// Every metric, the `calibration_` and `recalibration_` families expanded, in the order of the
/// documentation.
const std::vector<MetricInfo>& Metrics();

/// The metric called `name`, or nullptr.
const MetricInfo* FindMetric(const std::string& name);

/// False when no run of `s` can have a metric of presence `p` (e.g. `calibration_mass_kg` without
/// `calibration.source: skill`). True is necessary, not sufficient: a calibration can fail, an
/// event lie beyond the run's end.
bool CanBePresent(MetricPresence p, const scenario::Scenario& s);

/// What a scenario needs for a metric of presence `p`, e.g. "calibration.source: skill"; empty for
/// kAlways.
std::string PresenceRequirement(MetricPresence p);

/// The metrics table of scenarios/README.md (Markdown, one row per metric or per family member).
std::string MetricsMarkdown();

/// Checks that every `expect:` names a metric (else a "did you mean") that a run of `s` can
/// produce. Throws clever::InputError naming the scenario file (or the `--set` that set the
/// metric), the expectation's line and the key `expect.N.metric`. Call it before running.
void CheckExpectationMetrics(const scenario::Scenario& s);

}  // namespace clever::runner
