#pragma once
// `clever run --video/--frames ...` and `clever render RUN_DIR ...`: option parsing and actions,
// kept out of main.cc. Without the renderer (CLEVER_WITH_RENDER off) `run` gets no video options
// and `render` exits 2 saying so.
#include <CLI/CLI.hpp>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "clever/runner/runner.h"
#include "clever/scenario/scenario.h"

namespace clever::cli {

/// The options shared by `run` and `render`; empty strings and NaN mean "not given": from the
/// scenario's render: section.
struct VideoCliOptions {
  std::string video;
  std::string frames_dir;
  double every_s = std::numeric_limits<double>::quiet_NaN();
  double fps = std::numeric_limits<double>::quiet_NaN();
  std::string size;
  std::string camera;
  std::string quality;
  std::vector<std::string> no_overlay;
  /// Overlays switched on: scan (the run's head scans), model (the replay's model at the ICP pose).
  std::vector<std::string> overlay;
  bool no_video = false;  ///< `run --no-video`: not even the scenario's output.video
};

/// Adds --video, --fps, --size, --camera, --quality, --no-overlay, --overlay, --frames, --every;
/// with `for_run`, also --no-video.
void AddVideoOptions(CLI::App* command, VideoCliOptions* options, bool for_run = false);

class Recording;
struct RecordingDeleter {
  void operator()(Recording* r) const;
};
using RecordingPtr = std::unique_ptr<Recording, RecordingDeleter>;

/// When --video or --frames was given, or the scenario's output.video asks for
/// `options->out_dir`/video.mp4 (and not --no-video): checks the options against the scenario and
/// its model (exits 2 through clever::InputError), starts the encoder and sets options->on_frame,
/// frame_period_ticks and on_finish. Otherwise returns null and changes nothing. With the scan or
/// model overlay (--overlay, render.scan_points, render.localised_model) nothing is attached to the
/// run: the video is made after it from its recorded state.bin and outputs (as `clever render`),
/// so the run is the run without them.
RecordingPtr AttachRecording(const VideoCliOptions& cli, const scenario::Scenario& s,
                             runner::RunOptions* options);
/// After runner::Run: renders a deferred recording (the scan overlays) from the run's directory,
/// prints what was written (frames, effective fps, wall time against simulated time) and returns
/// `exit_code`, or 1 when the video could not be written.
int ReportRecording(const Recording& recording, const runner::RunResult& result, bool quiet,
                    int exit_code);

struct RenderCliOptions {
  std::string run_dir;
  std::string model;
  VideoCliOptions video;
};

/// Adds the `render` subcommand.
CLI::App* AddRenderCommand(CLI::App* app, RenderCliOptions* options);
/// `clever render RUN_DIR ...`; returns the exit code (throws clever::InputError for bad input).
int RunRenderCommand(const RenderCliOptions& options);

}  // namespace clever::cli
