#pragma once
/// One scenario run: the explicit loop of the testbed. Per physics tick: run the controllers that
/// are due (integer tick counts, never float time), write actuators and the operator's wrench,
/// mj_step, check stability, update the sensor models, log.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "clever/core/types.h"
#include "clever/runner/mobile_manipulator.h"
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

/// What a frame consumer (video, stills) sees at a frame tick: the simulation state after the step
/// and the controllers' and operator's quantities for overlays. Valid only during the callback.
struct FrameContext {
  std::int64_t tick = 0;
  double t_s = 0.0;
  const mjModel* model = nullptr;
  const mjData* data = nullptr;
  const ControlOutput* control =
      nullptr;        ///< the last control tick's output (mode, kappa, user wrench, goals)
  Wrench operator_W;  ///< what the operator applied: force in W, moment about the TCP
  Pose2 odometry_W;
};

struct RunOptions {
  std::string out_dir;  ///< where the outputs go; created if missing
  bool write_outputs = true;
  bool quiet = false;
  /// Called after the step at every tick where tick % frame_period_ticks == 0 (and at tick 0), when
  /// set.
  std::function<void(const FrameContext&)> on_frame;
  std::int64_t frame_period_ticks = 0;
  /// Called once when the run ends (complete or not), e.g. to finish or discard a video.
  std::function<void(bool complete)> on_finish;
};

/// Runs the scenario. Bad models or names throw clever::InputError before anything is written.
RunResult Run(const scenario::Scenario& s, const RunOptions& options);

/// Compares metrics with the scenario's expectations.
std::vector<ExpectationResult> EvaluateExpectations(
    const std::vector<scenario::Expectation>& expect, const std::map<std::string, double>& metrics);

}  // namespace clever::runner
