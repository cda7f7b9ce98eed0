#pragma once
/// Replaying a recorded run (RUN_DIR/state.bin) without simulating: `clever render RUN_DIR`.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>

#include "clever/render/run_recorder.h"
#include "clever/runner/golden.h"
#include "clever/scenario/scenario.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/state_file.h"

namespace clever::render {

/// A run directory opened for replay: its scenario (scenario.resolved.yaml), its model, its state
/// recording and, when present, its trajectory (trajectory.csv, else trajectory.partial.csv of a
/// failed run) for the controller values of the overlays.
///
/// The model is `model_path` when given, else summary.json's `model` (the path the run used, as
/// given or relative to the directory the run was started from), else the resolved scenario's
/// `model` relative to the directory of summary.json's `scenario_file`. The state file refuses a
/// model it was not recorded with.
class RecordedRun {
 public:
  /// Throws clever::InputError naming the file when something is missing or does not fit.
  explicit RecordedRun(const std::string& run_dir, const std::string& model_path = "");

  [[nodiscard]] const scenario::Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const std::string& model_path() const { return scenario_.model_path; }
  [[nodiscard]] const mjModel* model() const { return sim_->model(); }
  [[nodiscard]] const mjData* data() const { return sim_->data(); }
  [[nodiscard]] long frame_count() const { return states_->frame_count(); }
  /// Ticks between recorded states: round(1 / (logging.state_rate_hz * timestep_s)), as the runner.
  [[nodiscard]] std::int64_t state_period_ticks() const { return state_period_ticks_; }
  [[nodiscard]] bool has_trajectory() const { return !trajectory_.rows.empty(); }

  /// Loads recorded state `index` into data() and runs mj_forward; returns its tick.
  std::int64_t Load(long index);
  /// The overlay quantities at the loaded state: the operator's force from xfrc_applied of body
  /// `gripper`; mode, kappa, velocities, user force and preferred point from the first trajectory
  /// row at or after the state's time. That row holds the controller output in effect at that
  /// time whenever the log period divides the control period (the default: one row per control
  /// tick), because the output only changes right after a control tick's row is logged.
  [[nodiscard]] FrameQuantities Quantities() const;

 private:
  [[nodiscard]] double Column(std::size_t row, int column) const;

  scenario::Scenario scenario_;
  std::unique_ptr<sim::CleverSim> sim_;
  std::unique_ptr<sim::StateFileReader> states_;
  std::int64_t state_period_ticks_ = 1;
  runner::CsvTable trajectory_;
  int col_t_ = -1, col_mode_ = -1, col_kappa_ = -1, col_v_lin_ = -1, col_v_rot_ = -1;
  int col_support_ = -1;
  int col_user_fx_ = -1, col_user_mz_ = -1, col_op_phase_ = -1, col_pref_x_ = -1, col_pref_y_ = -1;
  int gripper_body_ = -1;
  std::int64_t tick_ = 0;
};

/// The video period for replaying `run` at about `fps`: a whole multiple k >= 1 of the state
/// period (k = round(period for fps / state period)), so every frame is a recorded state; put it
/// in RecorderOptions::video_period_ticks. Throws clever::InputError for fps <= 0.
std::int64_t ReplayVideoPeriodTicks(const RecordedRun& run, double fps);

/// Feeds every recorded state, in order, to `recorder` (the trails see all of them): a video frame
/// at states whose tick is a multiple of the recorder's video period, a still at the first state
/// at or after each multiple of its still period. Then calls recorder->Finish(true): the replayed
/// video is complete even when the recorded run failed (state.bin then ends at the failure).
/// Returns the number of states read.
long Replay(RecordedRun* run, RunRecorder* recorder);

}  // namespace clever::render
