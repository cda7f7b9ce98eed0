#include "render_commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>

#include "clever/build_info.h"
#include "clever/core/data_root.h"
#include "clever/core/error.h"
#include "clever/core/number_format.h"

#if CLEVER_WITH_RENDER
#include "clever/render/replay.h"
#include "clever/render/run_recorder.h"
#include "clever/sim/clever_sim.h"
#endif

namespace clever::cli {

#if CLEVER_WITH_RENDER

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

namespace {

/// The scenario's render: section with the command line's overrides; checks what needs no model.
render::Quality QualityOf(scenario::RenderQuality q) {
  switch (q) {
    case scenario::RenderQuality::kHigh:
      return render::Quality::kHigh;
    case scenario::RenderQuality::kBest:
      return render::Quality::kBest;
    case scenario::RenderQuality::kDraft:
      break;
  }
  return render::Quality::kDraft;
}

render::RecorderOptions MakeRecorderOptions(const scenario::RenderSettings& yaml,
                                            const VideoCliOptions& cli) {
  render::RecorderOptions o;
  o.video_path = cli.video;
  o.frames_dir = cli.frames_dir;
  if (!std::isnan(cli.every_s) && cli.frames_dir.empty())
    throw InputError("--every", 0, "", "needs --frames DIR");
  if (!cli.frames_dir.empty()) {
    o.every_s = std::isnan(cli.every_s) ? 1.0 : cli.every_s;
    if (!(o.every_s > 0) || !std::isfinite(o.every_s))
      throw InputError("--every", 0, "", FormatNumber(cli.every_s) + ": expected seconds > 0");
  }
  o.fps = yaml.fps;
  if (!std::isnan(cli.fps)) {
    if (!(cli.fps > 0) || !std::isfinite(cli.fps))
      throw InputError("--fps", 0, "", FormatNumber(cli.fps) + ": expected frames per second > 0");
    o.fps = cli.fps;
  }
  o.render.width = yaml.width;
  o.render.height = yaml.height;
  if (!cli.size.empty()) {
    static const std::regex kSize("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    if (!std::regex_match(cli.size, m, kSize))
      throw InputError("--size", 0, "", "'" + cli.size + "': expected WIDTHxHEIGHT, e.g. 1280x720");
    o.render.width = std::stoi(m[1].str());
    o.render.height = std::stoi(m[2].str());
  }
  const int w = o.render.width, h = o.render.height;
  if (w % 2 != 0 || h % 2 != 0 || w < 16 || h < 16 || w > 3840 || h > 2160) {
    throw InputError("--size", 0, "",
                     std::to_string(w) + "x" + std::to_string(h) +
                         ": expected an even width in [16, 3840] and an even height in [16, 2160]"
                         " (H.264 in yuv420p needs even sizes)");
  }
  o.render.quality =
      cli.quality.empty() ? QualityOf(yaml.quality) : render::QualityFromName(cli.quality);
  o.render.camera = render::CameraFromName(cli.camera.empty() ? yaml.camera : cli.camera);
  o.overlays.arrows = yaml.wrench_arrows;
  o.overlays.preferred = yaml.preferred_point;
  o.overlays.trails = yaml.trails;
  o.overlays.text = yaml.text_panel;
  for (const std::string& k : cli.no_overlay) {
    if (k == "arrows") {
      o.overlays.arrows = false;
    } else if (k == "preferred") {
      o.overlays.preferred = false;
    } else if (k == "trails") {
      o.overlays.trails = false;
    } else if (k == "text") {
      o.overlays.text = false;
    } else {
      throw InputError("--no-overlay", 0, "",
                       "'" + k + "': expected arrows, preferred, trails or text");
    }
  }
  return o;
}

/// The scan overlays asked for by the scenario's render: section and --overlay.
struct ScanOverlayRequest {
  bool scan = false;
  bool model = false;
  [[nodiscard]] bool any() const { return scan || model; }
};

ScanOverlayRequest ScanOverlaysOf(const scenario::RenderSettings& yaml,
                                  const VideoCliOptions& cli) {
  ScanOverlayRequest r{yaml.scan_points, yaml.localised_model};
  for (const std::string& k : cli.overlay) {
    if (k == "scan") {
      r.scan = true;
    } else if (k == "model") {
      r.model = true;
    } else {
      throw InputError("--overlay", 0, "", "'" + k + "': expected scan or model");
    }
  }
  return r;
}

/// The model overlay needs a replay (its localisation and model file).
void CheckModelOverlay(const ScanOverlayRequest& r, const scenario::Scenario& s) {
  if (r.model && !s.replay.enabled) {
    throw InputError("--overlay", 0, "",
                     "model: the run is not a replay (no replay: section, so no localisation); "
                     "--overlay scan draws its scans");
  }
}

/// The overlay of the run in `run_dir` for a scenario `s` as it was run.
std::shared_ptr<const render::ScanOverlay> MakeScanOverlay(const ScanOverlayRequest& r,
                                                           const scenario::Scenario& s,
                                                           const std::string& run_dir) {
  CheckModelOverlay(r, s);
  render::ScanOverlaySources src;
  src.run_dir = run_dir;
  src.scan = r.scan;
  if (r.model) src.model_cloud = s.replay.model_path;
  return std::make_shared<const render::ScanOverlay>(src);
}

void PrintScanOverlay(const render::ScanOverlay& o, std::ostream& out) {
  if (o.scans() > 0) {
    out << "  overlay: " << o.scan_points_kept() << " of " << o.scan_points_read()
        << " scan points of " << o.scans() << " scan(s), "
        << (o.has_line_times() ? "each from when its line was taken"
                               : "from the scan's end (its scan.json has no line times)")
        << "\n";
  }
  if (o.has_model()) {
    out << "  overlay: the model at the ICP pose from t = " << FormatQuantity(o.model_from_s(), "s")
        << "\n";
  }
}

std::string TimingText(const render::FrameTiming& t, double dt, double asked_fps) {
  std::string s = FormatQuantity(t.effective_fps(), "fps") + " (a frame every " +
                  std::to_string(t.period_ticks) + " ticks of " + FormatQuantity(dt * 1e3, "ms");
  if (std::abs(t.effective_fps() - asked_fps) > 1e-9 * asked_fps)
    s += "; the nearest whole number of ticks to the asked " + FormatQuantity(asked_fps, "fps");
  return s + ")";
}

void PrintOutputs(const render::RunRecorder& rec, const render::RecorderOptions& o, double dt,
                  std::ostream& out) {
  if (!o.video_path.empty()) {
    if (!rec.error().empty()) {
      out << "  video: NOT written: " << rec.error() << "\n";
    } else if (rec.video_written_path() != o.video_path) {
      out << "  video: the run failed; its frames up to the failure are in "
          << rec.video_written_path() << " (" << rec.video_frames() << " frames), no "
          << o.video_path << "\n";
    } else {
      out << "  video: " << o.video_path << ", " << rec.video_frames() << " frames "
          << o.render.width << "x" << o.render.height << " at "
          << TimingText(rec.video_timing(), dt, o.fps)
          << (rec.audio_muxed() ? ", with the run's audio.wav as its audio track" : "") << "\n";
    }
  }
  if (!o.frames_dir.empty()) {
    out << "  stills: " << rec.stills_written() << " PNGs in " << o.frames_dir << ", one every "
        << FormatQuantity(static_cast<double>(rec.still_timing().period_ticks) * dt, "s") << "\n";
  }
  if (rec.dropped_overlay_geoms() > 0) {
    out << "  warning: up to " << rec.dropped_overlay_geoms()
        << " overlay geoms a frame did not fit in the scene\n";
  }
}

}  // namespace

class Recording {
 public:
  /// Live: renders while the run goes on. Deferred (the scan overlays): renders `run_dir` after it.
  Recording(const render::RecorderOptions& o, double dt, ScanOverlayRequest deferred = {},
            std::string dir = "")
      : options(o),
        dt_s(dt),
        start(Clock::now()),
        deferred_overlays(deferred),
        run_dir(std::move(dir)) {
    if (!deferred.any()) recorder = std::make_unique<render::RunRecorder>(o, dt);
  }
  render::RecorderOptions options;
  double dt_s;
  Clock::time_point start;
  ScanOverlayRequest deferred_overlays;
  std::string run_dir;
  std::unique_ptr<render::RunRecorder> recorder;  ///< null while deferred
};

void RecordingDeleter::operator()(Recording* r) const { delete r; }

void AddVideoOptions(CLI::App* command, VideoCliOptions* o, bool for_run) {
  command->add_option("--video", o->video,
                      for_run ? "render while simulating: write an H.264 MP4 here"
                              : "write the replayed run as an H.264 MP4 here");
  if (for_run) {
    command->add_flag("--no-video", o->no_video,
                      "no video, even when the scenario's output.video asks for one");
  }
  command->add_option("--fps", o->fps,
                      "video frames per second (default render.fps, 30); the nearest whole "
                      "number of physics ticks a frame is used and reported");
  command->add_option("--size", o->size, "frame size WIDTHxHEIGHT, even (default 640x480)");
  command->add_option("--camera", o->camera,
                      "follow, top or a camera of the model (default render.camera, follow)");
  command->add_option("--quality", o->quality,
                      "draft (fast: no shadows, reflections, multisampling), high (shadows, "
                      "reflections) or best (also 4x multisampling; slow)");
  command
      ->add_option("--no-overlay", o->no_overlay,
                   "switch an overlay off: arrows, preferred, trails, text (repeatable, or "
                   "comma-separated)")
      ->delimiter(',');
  command
      ->add_option("--overlay", o->overlay,
                   "switch an overlay on: scan (the run's head scans, drawn as measured), model "
                   "(a replay's object model at the ICP pose) (repeatable, or comma-separated)")
      ->delimiter(',');
  command->add_option("--frames", o->frames_dir, "write PNG stills into this directory");
  command->add_option("--every", o->every_s, "with --frames: a still every SECONDS (default 1)");
}

RecordingPtr AttachRecording(const VideoCliOptions& given, const scenario::Scenario& s,
                             runner::RunOptions* options) {
  if (given.no_video && !given.video.empty())
    throw InputError("--no-video", 0, "", "given together with --video FILE");
  VideoCliOptions cli = given;
  if (cli.video.empty() && !cli.no_video && s.output.video) {
    cli.video = (std::filesystem::path(options->out_dir) / "video.mp4").string();
  }
  if (cli.video.empty() && cli.frames_dir.empty()) {
    if (!std::isnan(cli.every_s)) throw InputError("--every", 0, "", "needs --frames DIR");
    if (!std::isnan(cli.every_s) || !std::isnan(cli.fps) || !cli.size.empty() ||
        !cli.camera.empty() || !cli.quality.empty() || !cli.no_overlay.empty() ||
        !cli.overlay.empty()) {
      throw InputError("--video/--frames", 0, "",
                       "rendering options given without --video FILE or --frames DIR");
    }
    return nullptr;
  }
  render::RecorderOptions o = MakeRecorderOptions(s.render, cli);
  o.title = s.name;
  if (s.handover.enabled)
    o.audio_path = (std::filesystem::path(options->out_dir) / "audio.wav").string();
  if (o.render.camera.kind == render::CameraMode::Kind::kNamed) {
    const sim::CleverSim probe(s.model_path, s.timestep_s);  // the camera must exist before a run
    render::CheckCamera(probe.model(), o.render.camera);
  }
  const ScanOverlayRequest overlays = ScanOverlaysOf(s.render, cli);
  if (overlays.any()) {
    // The scans exist only once the run has taken them: the video is made from the run's outputs
    // after it (ReportRecording), and the run itself is the run without the overlay.
    CheckModelOverlay(overlays, s);
    if (!s.logging.state_file) {
      throw InputError(s.source_file, 0, "logging.state_file",
                       "false: the scan overlay's video is rendered from the run's state.bin");
    }
    return RecordingPtr(new Recording(o, s.timestep_s, overlays, options->out_dir));
  }
  RecordingPtr rec(new Recording(o, s.timestep_s));
  render::RunRecorder* r = rec->recorder.get();
  options->frame_period_ticks = r->callback_period_ticks();
  options->on_frame = [r](const runner::FrameContext& f) { r->OnFrame(f); };
  options->on_finish = [r](bool complete) { r->Finish(complete); };
  return rec;
}

int ReportRecording(const Recording& rec, const runner::RunResult& result, bool quiet,
                    int exit_code) {
  std::unique_ptr<render::RunRecorder> deferred;
  std::shared_ptr<const render::ScanOverlay> scan_overlay;
  if (!rec.recorder) {
    // The scan overlays: the run is over and its outputs are in place; render it from them.
    try {
      render::RecordedRun run(rec.run_dir);
      render::RecorderOptions ro = rec.options;
      scan_overlay = MakeScanOverlay(rec.deferred_overlays, run.scenario(), rec.run_dir);
      ro.scan_overlay = scan_overlay;
      render::CheckCamera(run.model(), ro.render.camera);
      ro.video_period_ticks = render::ReplayVideoPeriodTicks(run, ro.fps);
      deferred = std::make_unique<render::RunRecorder>(ro, rec.dt_s);
      (void)render::Replay(&run, deferred.get());
    } catch (const std::exception& e) {
      std::cout << "  video: NOT written: rendering the run with its scan overlay: " << e.what()
                << "\n";
      return 1;
    }
  }
  const render::RunRecorder& recorder = rec.recorder ? *rec.recorder : *deferred;
  const double wall = std::chrono::duration<double>(Clock::now() - rec.start).count();
  const bool failed = !recorder.error().empty();
  if (quiet && !failed && result.passed) return exit_code;
  PrintOutputs(recorder, rec.options, rec.dt_s, std::cout);
  if (scan_overlay) PrintScanOverlay(*scan_overlay, std::cout);
  std::cout << "  with rendering: " << FormatQuantity(result.sim_time_s, "s") << " simulated in "
            << FormatQuantity(wall, "s") << " wall ("
            << FormatQuantity(wall > 0 ? result.sim_time_s / wall : 0.0, "x")
            << " real time; rendering " << FormatQuantity(recorder.render_seconds(), "s")
            << (scan_overlay ? ", after the run from its state.bin" : "") << ")\n";
  return failed ? 1 : exit_code;
}

CLI::App* AddRenderCommand(CLI::App* app, RenderCliOptions* o) {
  auto* cmd = app->add_subcommand(
      "render", "re-render a recorded run (RUN_DIR/state.bin) to a video or stills, no simulation");
  cmd->add_option("RUN_DIR", o->run_dir, "output directory of `clever run`")->required();
  cmd->add_option("--model", o->model,
                  "the run's model file (default: found from RUN_DIR/summary.json)");
  AddVideoOptions(cmd, &o->video);
  return cmd;
}

namespace {

/// A directory `clever run` did not write (or none at all): say how to make it. The scenario of
/// the same name in scenarios/ (here or in the source tree), if there is one, is named.
void CheckIsRunDirectory(const std::string& run_dir) {
  const std::filesystem::path dir(run_dir);
  const bool is_dir = std::filesystem::is_directory(dir);
  if (is_dir && std::filesystem::exists(dir / "scenario.resolved.yaml")) return;
  const std::string name =
      dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  std::string scenario_file = "FILE.yaml";
  std::filesystem::path data_root = ".";
  try {
    data_root = DataRoot();
  } catch (const std::exception&) {
    // No shipped data found: only the working directory is searched.
  }
  for (const std::filesystem::path& root : {std::filesystem::path("."), data_root}) {
    const std::filesystem::path candidate = root / "scenarios" / (name + ".yaml");
    if (!name.empty() && std::filesystem::exists(candidate)) {
      scenario_file = root == "." ? ("scenarios/" + name + ".yaml") : candidate.string();
      break;
    }
  }
  throw InputError(run_dir, 0, "",
                   std::string(is_dir ? "not a run directory (no scenario.resolved.yaml)"
                                      : "no such run directory") +
                       ": run the scenario first, e.g. `clever run " + scenario_file + " --out " +
                       run_dir + "`, then render it");
}

}  // namespace

int RunRenderCommand(const RenderCliOptions& o) {
  const auto start = Clock::now();
  if (o.video.video.empty() && o.video.frames_dir.empty())
    throw InputError("render", 0, "", "nothing to render: give --video FILE and/or --frames DIR");
  CheckIsRunDirectory(o.run_dir);
  render::RecordedRun run(o.run_dir, o.model);
  const scenario::Scenario& s = run.scenario();
  render::RecorderOptions ro = MakeRecorderOptions(s.render, o.video);
  ro.title = s.name;
  // The run's sound (a hand-over's audio.wav), as in the video of the run itself.
  ro.audio_path = (std::filesystem::path(o.run_dir) / "audio.wav").string();
  render::CheckCamera(run.model(), ro.render.camera);
  ro.video_period_ticks = render::ReplayVideoPeriodTicks(run, ro.fps);
  const ScanOverlayRequest overlays = ScanOverlaysOf(s.render, o.video);
  if (overlays.any()) ro.scan_overlay = MakeScanOverlay(overlays, s, o.run_dir);
  render::RunRecorder rec(ro, s.timestep_s);
  const long states = render::Replay(&run, &rec);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << "replayed " << states << " recorded states of " << s.name << " (" << run.model_path()
            << ")" << (run.has_trajectory() ? "" : "; no trajectory: no controller overlays")
            << "\n";
  PrintOutputs(rec, ro, s.timestep_s, std::cout);
  if (ro.scan_overlay) PrintScanOverlay(*ro.scan_overlay, std::cout);
  if (!ro.video_path.empty() &&
      std::abs(rec.video_timing().effective_fps() - ro.fps) > 1e-9 * ro.fps) {
    std::cout << "  note: the recording holds a state every " << run.state_period_ticks()
              << " ticks; set logging.state_rate_hz for other frame rates\n";
  }
  std::cout << "  in " << FormatQuantity(wall, "s") << " wall\n";
  return rec.error().empty() ? 0 : 1;
}

#else  // built without the renderer

class Recording {};
void RecordingDeleter::operator()(Recording* r) const { delete r; }

void AddVideoOptions(CLI::App* command, VideoCliOptions* o, bool for_run) {
  // Accepted without the renderer, so scripts (and the scenario tests) can always say it.
  if (for_run)
    command->add_flag("--no-video", o->no_video, "no video (this build has no renderer)");
}

RecordingPtr AttachRecording(const VideoCliOptions& cli, const scenario::Scenario& s,
                             runner::RunOptions*) {
  if (s.output.video && !cli.no_video) {
    throw InputError(s.source_file, 0, "output.video",
                     "this clever was built without the renderer (CLEVER_WITH_RENDER off)");
  }
  return nullptr;
}

int ReportRecording(const Recording&, const runner::RunResult&, bool, int exit_code) {
  return exit_code;
}

CLI::App* AddRenderCommand(CLI::App* app, RenderCliOptions* o) {
  auto* cmd = app->add_subcommand("render", "re-render a recorded run (needs the renderer)");
  cmd->add_option("RUN_DIR", o->run_dir, "output directory of `clever run`");
  cmd->allow_extras();
  return cmd;
}

int RunRenderCommand(const RenderCliOptions&) {
  throw InputError("render", 0, "",
                   "this clever was built without the renderer (CLEVER_WITH_RENDER=OFF)");
}

#endif

}  // namespace clever::cli
