#include "clever/view/view_session.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>
#include <thread>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/core/number_format.h"
#include "clever/operator/recorded_timeline.h"
#include "clever/render/png_writer.h"
#include "clever/render/run_recorder.h"
#include "clever/sim/clever_sim.h"
#include "clever/view/live_window.h"
#include "clever/view/perturb_wrench.h"
#include "clever/view/tone_player.h"

namespace clever::view {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// A drag on the gripper or a body, tick by tick, for the disturbance log.
struct DisturbanceRow {
  double t_s = 0.0;
  int body = -1;
  Wrench wrench_W;  ///< force in W at the body's centre of mass, torque in W
};

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

/// All the digits a double needs to read back the same (the disturbance log is data, not prose).
std::string Exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name != nullptr ? name : "body " + std::to_string(body);
}

/// The session: the state the hooks share during one run and across resets.
class Session {
 public:
  Session(const scenario::Scenario& s, const ViewOptions& o, std::ostream& log)
      : s_(s), o_(o), log_(log) {
    if (!o.keep_operator) s_.operator_.segments.clear();  // the person replaces the script
    cameras_ = {render::CameraFromName(o.camera)};
    for (const char* c : {"follow", "top"}) {
      if (o.camera != c) cameras_.push_back(render::CameraFromName(c));
    }
  }

  ViewReport Run() {
    const sim::CleverSim probe(s_.model_path, s_.timestep_s);  // the window's model
    for (const render::CameraMode& c : cameras_) render::CheckCamera(probe.model(), c);
    for (int i = 0; i < probe.model()->ncam; ++i) {
      const char* name = mj_id2name(probe.model(), mjOBJ_CAMERA, i);
      if (name != nullptr) cameras_.push_back(render::CameraMode::Named(name));
    }
    if (!o_.select_body.empty() &&
        mj_name2id(probe.model(), mjOBJ_BODY, o_.select_body.c_str()) <= 0)
      throw InputError("--select", 0, "", "the model has no body named '" + o_.select_body + "'");
    WindowSettings ws;
    ws.width = o_.width;
    ws.height = o_.height;
    ws.quality = o_.quality;
    ws.title = "clever view: " + s_.name;
    window_ = std::make_unique<LiveWindow>(probe.model(), ws);
    if (s_.handover.enabled) {
      std::string why_not;
      tone_ = TonePlayer::Open(&why_not);
      if (!tone_)
        log_ << "view: " << why_not << ": the hand-over's tone is in the run's audio.wav only\n";
    }
    paused_ = o_.start_paused;
    for (;;) {
      RunOnce();
      if (quit_) break;
      if (reset_) continue;
      // The run ended before its last tick (a stop event, a failure): say so until Q or reset.
      if (o_.quit_at_end) break;
      WaitAfterRun();
      if (quit_) break;
    }
    tone_.reset();
    window_.reset();
    return report_;
  }

 private:
  void RunOnce() {
    ++report_.runs;
    reset_ = false;
    at_end_ = false;
    sim_ = nullptr;
    recorder_ = std::make_unique<op::TimelineRecorder>(s_.timestep_s);
    disturbance_rows_.clear();
    disturbed_body_ = -1;
    pending_hand_W_ = Wrench{};
    mjv_defaultPerturb(&perturb_);
    preselect_pending_ = !o_.select_body.empty();
    total_ticks_ = std::llround(s_.duration_s / s_.timestep_s);
    drawn_once_ = false;
    screenshot_done_ = o_.screenshot_path.empty();

    runner::RunOptions ro = o_.run;
    ro.out_dir = o_.out_dir;
    ro.quiet = true;
    ro.frame_period_ticks = 1;
    ro.on_frame = [this](const runner::FrameContext& f) { OnFrame(f); };
    ro.on_physics = [this](std::int64_t tick, sim::CleverSim& sim) { OnPhysics(tick, sim); };
    ro.on_operator = [this](std::int64_t tick, const op::Observation&, Wrench& hand_W) {
      if (!o_.keep_operator) hand_W = Wrench{};
      hand_W.force_N += pending_hand_W_.force_N;
      hand_W.torque_Nm += pending_hand_W_.torque_Nm;
      recorder_->Add(tick, hand_W);
    };
    ro.stop_requested = [this] { return (quit_ || reset_) && !at_end_; };
    overlay_.reset();
    Anchor();
    report_.last_run = runner::Run(s_, ro);
    if (!at_end_ && !reset_ && !quit_) log_ << "view: the run ended: " << Verdict() << "\n";
    if (quit_ && !at_end_) report_.quit_by_user = true;
    WriteLogs();
  }

  [[nodiscard]] std::string Verdict() const {
    const runner::RunResult& r = report_.last_run;
    if (!r.failure.empty()) return "incomplete (" + r.failure + ")";
    return r.passed ? "PASSED" : "FAILED (an expectation failed)";
  }

  void WriteLogs() {
    if (!o_.record_timeline.empty() && recorder_) {
      std::ostringstream comment;
      comment << "clever view, scenario " << s_.name << ", tick period " << s_.timestep_s << " s, "
              << recorder_->last_tick() + 1 << " ticks; the hand's wrench at the TCP";
      WriteFileAtomically(o_.record_timeline,
                          op::FormatRecordedTimeline(recorder_->rows(), comment.str()));
      report_.timeline_rows = static_cast<long>(recorder_->rows().size());
    }
    if (o_.out_dir.empty()) return;
    std::string csv = "t_s,body,fx_N,fy_N,fz_N,tx_Nm,ty_Nm,tz_Nm\n";
    for (const DisturbanceRow& r : disturbance_rows_) {
      csv += Exact(r.t_s) + "," + disturbance_names_[static_cast<std::size_t>(r.body)];
      for (int i = 0; i < 3; ++i) csv += "," + Exact(r.wrench_W.force_N[i]);
      for (int i = 0; i < 3; ++i) csv += "," + Exact(r.wrench_W.torque_Nm[i]);
      csv += "\n";
    }
    fs::create_directories(o_.out_dir);
    WriteFileAtomically((fs::path(o_.out_dir) / "disturbances.csv").string(), csv);
  }

  // --- the hooks ---

  void OnPhysics(std::int64_t tick, sim::CleverSim& sim) {
    sim_ = &sim;
    const mjModel* m = sim.model();
    if (disturbance_names_.empty()) {
      for (int b = 0; b < m->nbody; ++b) disturbance_names_.push_back(BodyName(m, b));
    }
    if (preselect_pending_) {  // --select: from the run's first tick
      perturb_.select = mj_name2id(m, mjOBJ_BODY, o_.select_body.c_str());
      preselect_pending_ = false;
    }
    const BodyWrench bw = PerturbWrench(m, sim.mutable_data(), perturb_);
    const double t_s = static_cast<double>(tick) * s_.timestep_s;
    pending_hand_W_ = Wrench{};
    int disturbed = -1;
    if (bw.body > 0 && InSubtree(m, bw.body, sim.gripper_body())) {
      // The operator's hand: force at the TCP, moment about it (applied on the next tick).
      pending_hand_W_ =
          Limited(AboutPoint(sim.data(), bw, sim.X_WTcp().p), o_.max_force_N, o_.max_torque_Nm);
    } else if (bw.body > 0) {
      const Wrench w = Limited(Wrench{bw.force_W_N, bw.torque_W_Nm}, o_.max_disturbance_N,
                               o_.max_disturbance_Nm);
      sim.SetBodyWrench_W(bw.body, w.force_N, w.torque_Nm);
      disturbed = bw.body;
      disturbance_rows_.push_back({t_s, bw.body, w});
      disturbance_peak_N_ = std::max(disturbance_peak_N_, w.force_N.norm());
      last_disturbance_N_ = w.force_N.norm();
      if (disturbed_body_ != disturbed) {
        disturbance_start_s_ = t_s;
        disturbance_peak_N_ = w.force_N.norm();
        ++report_.disturbances;
        log_ << "view: t = " << FormatFixed(t_s, 3) << " s: external disturbance on '"
             << BodyName(m, bw.body) << "' (mouse drag) starts\n";
      }
    }
    if (disturbed_body_ > 0 && disturbed_body_ != disturbed) {
      sim.SetBodyWrench_W(disturbed_body_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      log_ << "view: t = " << FormatFixed(t_s, 3) << " s: external disturbance on '"
           << BodyName(m, disturbed_body_) << "' ends after "
           << FormatFixed(t_s - disturbance_start_s_, 3) << " s, peak "
           << FormatFixed(disturbance_peak_N_, 1) << " N\n";
    }
    disturbed_body_ = disturbed;
  }

  void OnFrame(const runner::FrameContext& f) {
    if (!overlay_) {
      render::OverlaySwitches sw;
      overlay_ = std::make_unique<render::OverlayBuilder>(f.sim->model(), sw, s_.name);
    }
    last_t_s_ = f.t_s;
    const bool last = f.tick >= total_ticks_;
    if (f.tick % trail_ticks_ == 0) overlay_->AddTrailPoints(f.sim->data());
    if (step_ticks_ > 0) {
      --step_ticks_;
      if (step_ticks_ == 0) paused_ = true;
    }
    // Pace to the wall clock every few milliseconds of simulated time, and draw at the frame rate.
    const bool pace = f.tick % kPaceTicks == 0 || last || paused_;
    if (!pace) return;
    HandleInput(f);
    if (tone_) tone_->Play(paused_ ? 0.0 : f.tone_hz, paused_ ? 0.0 : f.tone_amplitude);
    const Clock::time_point now = Clock::now();
    double behind_s = 0.0;
    if (!paused_) {
      const double ahead_s = (f.t_s - anchor_sim_s_) / rate_ - Seconds(now - anchor_wall_);
      if (ahead_s > 0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(ahead_s));
      } else if (ahead_s < -kMaxLag_s) {
        ++report_.catch_ups;  // behind the clock: start again from here
        Anchor(f.t_s);
      } else {
        behind_s = -ahead_s;
      }
    }
    UpdateStats(f.t_s);
    const Clock::time_point after = Clock::now();
    // A frame is due 1/fps after the last one was due (the draw's own time counts); while the
    // simulation is behind the clock the physics goes first, but a frame at least every
    // kMaxFrameGap_s.
    const double since_draw_s = Seconds(after - last_draw_);
    const bool due =
        since_draw_s >= 1.0 / o_.fps && (behind_s < 0.5 / o_.fps || since_draw_s >= kMaxFrameGap_s);
    if (!drawn_once_ || due || paused_ || last) {
      // On the grid of frame times while it keeps up (checks come every kPaceTicks, a little
      // after a frame falls due), from now when it does not.
      const auto period =
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o_.fps));
      last_draw_ =
          (drawn_once_ && due && since_draw_s < 2.0 / o_.fps) ? last_draw_ + period : after;
      DrawFrame(f);
      if (!paused_) ++frames_drawn_;
    }
    // The clock starts when the first frame is on screen (not when the run's set-up began).
    if (f.tick == 0 && !paused_) {
      Anchor(0.0);
      stats_open_ = false;
    }
    while ((paused_ && step_ticks_ == 0) && !quit_ && !reset_) {
      if (tone_) tone_->Silence();
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      HandleInput(f);
      DrawFrame(f);
      if (!paused_) Anchor(f.t_s);
    }
    if (last) AtEnd(f);
  }

  /// The last tick: the run is complete; wait for Q or a reset unless told to quit.
  void AtEnd(const runner::FrameContext& f) {
    at_end_ = true;
    if (tone_) tone_->Silence();
    log_ << "view: the run reached its end at t = " << FormatFixed(f.t_s, 3) << " s\n";
    if (o_.quit_at_end) {
      quit_ = true;
      return;
    }
    while (!quit_ && !reset_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      HandleInput(f);
      DrawFrame(f);
    }
  }

  void WaitAfterRun() {
    while (!quit_ && !reset_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      for (const InputEvent& e : window_->PollEvents()) HandleKeyOnly(e);
      if (window_->CloseRequested()) quit_ = true;
      window_->DrawMessage("The run ended at t = " + FormatFixed(last_t_s_, 2) +
                           " s: " + Verdict() + "\nBackspace: run it again    Q / Esc: quit");
    }
  }

  // --- input ---

  void HandleKeyOnly(const InputEvent& e) {
    if (e.kind != InputEvent::Kind::kKey || e.action == GLFW_RELEASE) return;
    switch (e.code) {
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE:
        quit_ = true;
        break;
      case GLFW_KEY_BACKSPACE:
        reset_ = true;
        log_ << "view: reset at t = " << FormatFixed(last_t_s_, 3) << " s\n";
        break;
      default:
        break;
    }
  }

  void HandleInput(const runner::FrameContext& f) {
    for (const InputEvent& e : window_->PollEvents()) {
      switch (e.kind) {
        case InputEvent::Kind::kKey:
          if (e.action != GLFW_RELEASE) OnKey(e, f);
          break;
        case InputEvent::Kind::kButton:
          OnButton(e, f);
          break;
        case InputEvent::Kind::kCursor:
          OnCursor(e, f);
          break;
        case InputEvent::Kind::kScroll:
          if (!free_camera_) window_->FreeCameraFrom(f.sim->data(), cameras_[camera_index_]);
          free_camera_ = true;
          window_->MoveFreeCamera(mjMOUSE_ZOOM, 0.0, -0.05 * e.y * window_->height());
          break;
      }
    }
    if (window_->CloseRequested()) quit_ = true;
  }

  void OnKey(const InputEvent& e, const runner::FrameContext& f) {
    switch (e.code) {
      case GLFW_KEY_SPACE:
        paused_ = !paused_;
        step_ticks_ = 0;
        break;
      case GLFW_KEY_RIGHT:
        if (paused_) {
          step_ticks_ = 1;  // one physics tick, then paused again
          paused_ = false;
        } else {
          paused_ = true;
        }
        break;
      case GLFW_KEY_S:
        rate_ = rate_ == 1.0 ? o_.slow_factor : 1.0;
        Anchor(f.t_s);
        break;
      case GLFW_KEY_C:
        camera_index_ = (camera_index_ + 1) % (cameras_.size() + 1);
        free_camera_ = camera_index_ == cameras_.size();
        if (free_camera_) {
          window_->FreeCameraFrom(f.sim->data(), cameras_[0]);
          camera_index_ = cameras_.size();
        }
        break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1:
        help_ = !help_;
        break;
      case GLFW_KEY_G:
        perturb_.select = f.sim->gripper_body();
        mju_zero3(perturb_.localpos);
        break;
      case GLFW_KEY_P:
        screenshot_requested_ = true;
        break;
      default:
        HandleKeyOnly(e);
        break;
    }
  }

  void OnButton(const InputEvent& e, const runner::FrameContext& f) {
    cursor_x_ = e.x;
    cursor_y_ = e.y;
    if (e.action == GLFW_RELEASE) {
      perturb_.active = 0;
      camera_drag_ = false;
      return;
    }
    const bool left = e.code == GLFW_MOUSE_BUTTON_LEFT;
    const bool right = e.code == GLFW_MOUSE_BUTTON_RIGHT;
    const bool shift = (e.mods & GLFW_MOD_SHIFT) != 0;
    const Clock::time_point now = Clock::now();
    if (left && (e.mods & GLFW_MOD_CONTROL) == 0 && Seconds(now - last_left_press_) < 0.35) {
      // Double click: select the body under the cursor (none: deselect).
      mjtNum p_W[3] = {0, 0, 0};
      const int body = window_->Select(f.sim->data(), e.x, e.y, p_W);
      perturb_.select = body > 0 ? body : 0;
      if (body > 0) {
        const mjData* d = f.sim->data();
        mjtNum rel[3];
        mju_sub3(rel, p_W, d->xpos + 3 * body);
        mju_mulMatTVec(perturb_.localpos, d->xmat + 9 * body, rel, 3, 3);
      }
      last_left_press_ = Clock::time_point{};
      return;
    }
    if (left) last_left_press_ = now;
    if ((e.mods & GLFW_MOD_CONTROL) != 0 && perturb_.select > 0 && sim_ != nullptr &&
        (left || right)) {
      // Ctrl + right: push (horizontal plane; with Shift, the view plane); Ctrl + left: twist.
      window_->InitPerturb(sim_->mutable_data(), &perturb_);
      perturb_.active = right ? mjPERT_TRANSLATE : mjPERT_ROTATE;
      drag_action_ = right ? (shift ? mjMOUSE_MOVE_V : mjMOUSE_MOVE_H)
                           : (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V);
      return;
    }
    if (!free_camera_) {
      window_->FreeCameraFrom(f.sim->data(), cameras_[camera_index_]);
      free_camera_ = true;
      camera_index_ = cameras_.size();
    }
    camera_drag_ = true;
    drag_action_ = left ? (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V)
                        : (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V);
  }

  void OnCursor(const InputEvent& e, const runner::FrameContext& f) {
    const double dx = e.x - cursor_x_;
    const double dy = e.y - cursor_y_;
    cursor_x_ = e.x;
    cursor_y_ = e.y;
    if (perturb_.active != 0) {
      window_->MovePerturb(f.sim->data(), drag_action_, dx, dy, &perturb_);
    } else if (camera_drag_) {
      window_->MoveFreeCamera(drag_action_, dx, dy);
    }
  }

  // --- drawing ---

  void DrawFrame(const runner::FrameContext& f) {
    render::FrameQuantities q = render::QuantitiesFrom(f);
    render::Overlay ov = overlay_->Build(f.sim->data(), q);
    ov.text_lines.push_back("view   " + FormatFixed(shown_fps_, 1) + " fps, RT " +
                            FormatFixed(shown_rtf_, 2) + "x");
    std::string state = at_end_ ? "end (Backspace: again, Q: quit)"
                        : paused_
                            ? "paused"
                            : (rate_ == 1.0 ? "running" : "slow " + FormatFixed(rate_, 2) + "x");
    ov.text_lines.push_back("state  " + state);
    if (perturb_.select > 0) {
      const mjModel* m = f.sim->model();
      const bool gripper = InSubtree(m, perturb_.select, f.sim->gripper_body());
      std::string line = "select " + BodyName(m, perturb_.select);
      if (perturb_.active != 0) {
        line += gripper ? ": hand " + FormatFixed(pending_hand_W_.force_N.norm(), 1) + " N"
                        : ": disturbance " + FormatFixed(last_disturbance_N_, 1) + " N";
      }
      ov.text_lines.push_back(line);
    }
    ov.text_lines.push_back(help_ ? "H: hide help" : "H: help");
    const bool want_shot =
        screenshot_requested_ || (!screenshot_done_ && f.t_s >= o_.screenshot_at_s);
    window_->Draw(f.sim->data(), ov, cameras_[std::min(camera_index_, cameras_.size() - 1)],
                  free_camera_, perturb_, help_ ? HelpText() : "", want_shot ? &rgb_ : nullptr);
    drawn_once_ = true;
    if (want_shot) {
      std::string path = o_.screenshot_path;
      if (screenshot_requested_ || screenshot_done_) {
        path = (fs::path(o_.out_dir.empty() ? "." : o_.out_dir) /
                ("screenshot_" + std::to_string(++screenshots_) + ".png"))
                   .string();
      }
      if (!fs::path(path).parent_path().empty())
        fs::create_directories(fs::path(path).parent_path());
      render::PngWriter::WriteFile(path, window_->width(), window_->height(), rgb_);
      log_ << "view: wrote " << path << " (t = " << FormatFixed(f.t_s, 2) << " s)\n";
      if (!screenshot_requested_) screenshot_done_ = true;
      screenshot_requested_ = false;
    }
  }

  // --- clock ---

  /// The pacing's reference: simulated time t_s is now (the statistics go on).
  void Anchor(double t_s = 0.0) {
    anchor_sim_s_ = t_s;
    anchor_wall_ = Clock::now();
  }

  void UpdateStats(double t_s) {
    const Clock::time_point now = Clock::now();
    if (paused_) {
      stats_open_ = false;
      return;
    }
    if (!stats_open_) {
      stats_sim_s_ = t_s;
      stats_wall_ = now;
      stats_frames_ = frames_drawn_;
      stats_open_ = true;
      return;
    }
    const double wall_s = Seconds(now - stats_wall_);
    if (wall_s < 1.0) return;
    // A whole window of running: it counts in the panel and in the report.
    shown_fps_ = static_cast<double>(frames_drawn_ - stats_frames_) / wall_s;
    shown_rtf_ = (t_s - stats_sim_s_) / wall_s;
    report_.frames += frames_drawn_ - stats_frames_;
    report_.running_wall_s += wall_s;
    report_.running_sim_s += t_s - stats_sim_s_;
    stats_sim_s_ = t_s;
    stats_wall_ = now;
    stats_frames_ = frames_drawn_;
  }

  static constexpr std::int64_t kPaceTicks = 5;
  static constexpr double kMaxLag_s = 0.2;
  static constexpr double kMaxFrameGap_s = 0.25;
  static constexpr std::int64_t trail_ticks_ = 20;

  scenario::Scenario s_;
  ViewOptions o_;
  std::ostream& log_;
  ViewReport report_;
  std::unique_ptr<LiveWindow> window_;
  std::unique_ptr<TonePlayer> tone_;
  std::vector<render::CameraMode> cameras_;
  std::size_t camera_index_ = 0;
  bool free_camera_ = false;
  std::unique_ptr<render::OverlayBuilder> overlay_;
  sim::CleverSim* sim_ = nullptr;
  mjvPerturb perturb_{};
  int drag_action_ = mjMOUSE_NONE;
  bool camera_drag_ = false;
  double cursor_x_ = 0, cursor_y_ = 0;
  Clock::time_point last_left_press_{};
  Wrench pending_hand_W_;
  int disturbed_body_ = -1;
  double disturbance_start_s_ = 0, disturbance_peak_N_ = 0, last_disturbance_N_ = 0;
  std::vector<DisturbanceRow> disturbance_rows_;
  std::vector<std::string> disturbance_names_;
  std::unique_ptr<op::TimelineRecorder> recorder_;
  std::int64_t total_ticks_ = 0;
  bool paused_ = false, quit_ = false, reset_ = false, at_end_ = false, help_ = false;
  int step_ticks_ = 0;
  double rate_ = 1.0;
  double last_t_s_ = 0;
  double anchor_sim_s_ = 0;
  Clock::time_point anchor_wall_{};
  Clock::time_point last_draw_{};
  bool drawn_once_ = false;
  bool preselect_pending_ = false;
  double stats_sim_s_ = 0;
  Clock::time_point stats_wall_{};
  long stats_frames_ = 0;
  long frames_drawn_ = 0;  ///< while running, over all runs
  bool stats_open_ = false;
  double shown_fps_ = 0, shown_rtf_ = 0;
  bool screenshot_requested_ = false, screenshot_done_ = true;
  int screenshots_ = 0;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace

std::string HelpText() {
  return "Space\tpause / run\n"
         "Right\tone physics tick (when paused)\n"
         "S\tslow motion on / off\n"
         "Backspace\treset: run again from the start\n"
         "C\tcamera: follow, top, the model's, free\n"
         "H, F1\tthis help\n"
         "G\tselect the gripper\n"
         "double click\tselect a body\n"
         "Ctrl + right drag\tpush the selected body (+ Shift: in the view plane)\n"
         "Ctrl + left drag\ttwist it\n"
         "left / right drag\tturn / move the (free) camera\n"
         "scroll\tzoom the (free) camera\n"
         "P\tscreenshot into the output directory\n"
         "Q, Esc\tquit";
}

ViewReport RunView(const scenario::Scenario& s, const ViewOptions& options, std::ostream& log) {
  const std::string why = DisplayProblem();
  if (!why.empty()) throw NoDisplayError(why);
  Session session(s, options, log);
  return session.Run();
}

}  // namespace clever::view
