#pragma once
/// One scenario run: the explicit loop of the testbed. Per physics tick: events, the controllers
/// and skills that are due (integer tick counts, never float time), the operator's wrench and the
/// servo setpoints, mj_step, the stability check, the sensor models, the records. The parts it is
/// built from: run_components (set-up), skill.h (the skill interface), trajectory_row_maker,
/// run_summary, expectations.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "clever/core/types.h"
#include "clever/operator/observation.h"
#include "clever/runner/control_io.h"
#include "clever/runner/expectations.h"
#include "clever/scenario/scenario.h"

namespace clever::sim {
class CleverSim;
}  // namespace clever::sim

namespace clever::runner {

struct RunResult {
  bool complete = false;  ///< ran to the end without a stability failure
  bool passed = false;    ///< complete and every expectation held
  std::string failure;    ///< cause of an incomplete run, with its time
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long steps = 0;
  std::map<std::string, double> metrics;
  std::vector<ExpectationResult> expectations;
  std::vector<scenario::Expectation> skipped_expectations;  ///< not evaluated (RunOptions)
  std::string skipped_reason;
  std::vector<std::string> warnings;
};

/// What a frame consumer (video, stills) sees at a frame tick: the simulation after the step and
/// the controllers' and operator's quantities for overlays. Valid only during the callback.
struct FrameContext {
  std::int64_t tick = 0;
  double t_s = 0.0;
  const sim::CleverSim* sim = nullptr;  ///< the physics adapter (model and data of this instant)
  const ControlOutput* control =
      nullptr;              ///< the last control tick's output (mode, kappa, user wrench, goals)
  Wrench operator_W;        ///< what the operator applied: force in W, moment about the TCP
  int operator_phase = -1;  ///< the sideways worker's phase code (-1: none active)
  Pose2 odometry_W;
  double tone_hz = 0.0;         ///< the hand-over's tone at this instant (0: silent or none) ...
  double tone_amplitude = 0.0;  ///< ... and its amplitude (of full scale), as audio.wav has them
};

struct RunOptions {
  std::string out_dir;  ///< where the outputs go; created if missing
  bool write_outputs = true;
  bool quiet = false;
  /// Called after the step at every tick where tick % frame_period_ticks == 0 (and at tick 0), when
  /// set.
  std::function<void(const FrameContext&)> on_frame;
  std::int64_t frame_period_ticks = 0;
  /// Called at every control tick with the simulated time and the scenario's duration (progress).
  std::function<void(double t_s, double duration_s)> on_progress;
  /// Expectations the caller took out of the scenario (--no-expect, a shortened run), and why: the
  /// summary lists them as skipped.
  std::vector<scenario::Expectation> skipped_expectations;
  std::string skipped_reason;
  /// Called once when the run ends (complete or not), e.g. to finish or discard a video.
  std::function<void(bool complete)> on_finish;
  /// Called at every control tick, after the controllers and skills and before the arm bridge and
  /// the platform's limits take the commands, with the readings they had and what they produced:
  /// a caller's own control law (the Python bindings) may rewrite `out.q_goal`, `out.v_lin_mps` and
  /// `out.v_rot_radps` (the platform's velocity limits still apply). Not called when unset.
  std::function<void(const ControlInput& in, ControlOutput& out)> on_control;
  /// Called at every physics tick, after the scenario's operator and before the step, with what the
  /// operator sees and the wrench it applies at the TCP (force in W, moment in W about the TCP): a
  /// caller's own operator model may rewrite `hand_W`. The op_* columns and the operator metrics
  /// report the rewritten wrench. Not called when unset.
  std::function<void(std::int64_t tick, const op::Observation& obs, Wrench& hand_W)> on_operator;
  /// Called at every physics tick just before the step, after the operator's and the hand-over
  /// worker's wrenches are written, with the simulation of the instant before the step: a caller
  /// may read it and put external wrenches on bodies other than the gripper
  /// (sim::CleverSim::SetBodyWrench_W, held until changed; on the hand-over's object it replaces
  /// the worker's wrench of this tick), e.g. the viewer's mouse drag on an object or the platform.
  /// Not called when unset.
  std::function<void(std::int64_t tick, sim::CleverSim& sim)> on_physics;
  /// Polled at every physics tick after its records: true ends the run there, incomplete, with
  /// RunResult::failure "stopped by the caller at t = ... s" (e.g. the viewer's reset or quit).
  std::function<bool()> stop_requested;
};

/// Runs the scenario. Bad models or names throw clever::InputError before anything is written.
RunResult Run(const scenario::Scenario& s, const RunOptions& options);

}  // namespace clever::runner
