#pragma once
/// `clever view`: a scenario run live in a window (live_window.h) through runner::Run's hooks: the
/// run is paced to the wall clock in on_frame (which also polls the input, draws, and blocks while
/// paused); a mouse drag on the gripper is added to the operator's wrench at the TCP in
/// on_operator (the path a scripted hand takes: the F/T sensor, calibration, guidance and kappa
/// see it as they would a scripted one); a drag on any other body is an external disturbance put
/// on that body in on_physics and logged; reset and quit end the run through stop_requested.
#include <iosfwd>
#include <string>

#include "clever/render/quality_preset.h"
#include "clever/runner/runner.h"
#include "clever/scenario/scenario.h"

namespace clever::view {

struct ViewOptions {
  std::string out_dir;            ///< the run's outputs (trajectory.csv, summary.json, ...)
  bool keep_operator = false;     ///< true: the scenario's operator plays and the mouse adds to it
  std::string select_body;        ///< a body selected from the start ("" none), e.g. "gripper"
  std::string record_timeline;    ///< where the applied hand wrench is written ("" none)
  std::string camera = "follow";  ///< follow, top or a camera of the model; C cycles, with free
  render::Quality quality = render::Quality::kDraft;
  int width = 1280;
  int height = 800;
  double fps = 30.0;                  ///< frames drawn per wall second (at most)
  double slow_factor = 0.2;           ///< S: simulated seconds per wall second in slow motion
  double max_force_N = 60.0;          ///< limit of the mouse's force on the gripper
  double max_torque_Nm = 8.0;         ///< limit of its moment about the TCP
  double max_disturbance_N = 2000.0;  ///< limit of a drag's force on another body
  double max_disturbance_Nm = 500.0;
  bool quit_at_end = false;  ///< close when the run ends instead of waiting for Q
  bool start_paused = false;
  std::string screenshot_path;  ///< a PNG of the window at screenshot_at_s ("" none)
  double screenshot_at_s = 0.0;
  std::string scenario_file;  ///< for the replay command printed at the end
  runner::RunOptions run;     ///< skipped expectations and their reason (--no-expect)
};

/// What the session did, for the CLI's report and the benchmark.
struct ViewReport {
  runner::RunResult last_run;
  bool quit_by_user = false;  ///< Q, Esc or the window closed before the run's end
  int runs = 0;               ///< 1 + the resets
  /// Over the whole one-second windows of wall time while running (not paused, not at the end):
  long frames = 0;              ///< frames drawn in them
  double running_wall_s = 0.0;  ///< their wall time
  double running_sim_s = 0.0;   ///< the simulated time they covered
  int catch_ups = 0;            ///< times the simulation fell more than 0.2 s behind the clock
  long timeline_rows = 0;       ///< rows written to the timeline file
  int disturbances = 0;         ///< drags on bodies other than the gripper
  [[nodiscard]] double frames_per_s() const {
    return running_wall_s > 0 ? static_cast<double>(frames) / running_wall_s : 0.0;
  }
  [[nodiscard]] double real_time_factor() const {
    return running_wall_s > 0 ? running_sim_s / running_wall_s : 0.0;
  }
};

/// Runs the session until the user quits (or the run ends, with quit_at_end). Throws
/// NoDisplayError (live_window.h) when no window can be opened, clever::InputError for bad
/// options (an unknown body or camera). Progress and the disturbance log go to `log`.
ViewReport RunView(const scenario::Scenario& s, const ViewOptions& options, std::ostream& log);

/// The keys, one a line, each "KEYS<tab>WHAT", as the help overlay shows them.
std::string HelpText();

}  // namespace clever::view
