#include "clever/render/run_recorder.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <utility>

#include "clever/core/error.h"
#include "clever/core/number_format.h"
#include "clever/operator/sideways_worker.h"
#include "clever/render/audio_mux.h"
#include "clever/sim/clever_sim.h"

namespace clever::render {
namespace fs = std::filesystem;

namespace {

/// `dir/video.mp4` -> `dir/video.partial.mp4`.
std::string PartialName(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + ".partial" + p.extension().string())).string();
}

}  // namespace

FrameTiming FrameTimingForPeriod(std::int64_t period_ticks, double timestep_s) {
  if (period_ticks < 1 || !(timestep_s > 0)) {
    throw InputError("frame period of " + std::to_string(period_ticks) + " ticks of " +
                     std::to_string(timestep_s) + " s: expected at least one tick of > 0 s");
  }
  // rate = 1 / (period * dt) as a fraction over microseconds: exact for timesteps that are whole
  // microseconds, which the scenario's timestep bounds (0.1 to 10 ms) make the usual case.
  const long long frame_us = std::llround(static_cast<double>(period_ticks) * timestep_s * 1e6);
  long long num = 1000000, den = std::max<long long>(1, frame_us);
  const long long g = std::gcd(num, den);
  num /= g;
  den /= g;
  FrameTiming t;
  t.period_ticks = period_ticks;
  t.rate_num = static_cast<int>(num);
  t.rate_den = static_cast<int>(den);
  return t;
}

FrameTiming FrameTimingFor(double fps, double timestep_s) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw InputError("frame rate " + std::to_string(fps) + ": expected a number > 0");
  if (!(timestep_s > 0)) throw InputError("timestep " + std::to_string(timestep_s) + " s");
  const std::int64_t period = std::max<std::int64_t>(1, std::llround(1.0 / (fps * timestep_s)));
  return FrameTimingForPeriod(period, timestep_s);
}

CameraMode CameraFromName(const std::string& name) {
  if (name == "follow") return CameraMode::Follow("base");
  if (name == "top") return CameraMode::Top("base");
  return CameraMode::Named(name);
}

void CheckCamera(const mjModel* m, const CameraMode& camera) {
  if (camera.kind == CameraMode::Kind::kNamed) {
    if (mj_name2id(m, mjOBJ_CAMERA, camera.name.c_str()) >= 0) return;
    std::string names;
    for (int i = 0; i < m->ncam; ++i) {
      const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
      if (n == nullptr) continue;
      names += (names.empty() ? "" : ", ") + std::string(n);
    }
    throw InputError("--camera", 0, "",
                     "unknown camera '" + camera.name +
                         "': expected follow, top or a camera of "
                         "the model (" +
                         (names.empty() ? "it has none" : names) + ")");
  }
  if (!camera.name.empty() && mj_name2id(m, mjOBJ_BODY, camera.name.c_str()) < 0) {
    throw InputError("--camera", 0, "", "the model has no body '" + camera.name + "' to follow");
  }
}

Quality QualityFromName(const std::string& name) {
  if (name == "draft") return Quality::kDraft;
  if (name == "high") return Quality::kHigh;
  if (name == "best") return Quality::kBest;
  throw InputError("--quality", 0, "", "'" + name + "': expected draft, high or best");
}

std::string ModeName(int mode) {
  switch (mode) {
    case 0:
      return "hold";
    case 1:
      return "guidance";
    case 2:
      return "shunting";
    case 3:
      return "calibration";
    case 4:
      return "teach: robot drives";  // the scan posture, a crude move of the GUI
    case 5:
      return "replay";
    case 10:
      return "hand-over: present";
    case 11:
      return "hand-over: wait";
    case 12:
      return "hand-over: confirm";
    case 13:
      return "hand-over: release";
    case 14:
      return "hand-over: retract";
    case 15:
      return "hand-over: done";
    case 16:
      return "hand-over: timed out";
    case 17:
      return "hand-over: aborted";
    default:
      return "mode " + std::to_string(mode);
  }
}

FrameQuantities QuantitiesFrom(const runner::FrameContext& f) {
  FrameQuantities q;
  q.t_s = f.t_s;
  if (f.control != nullptr) {
    q.has_control = true;
    q.mode = static_cast<int>(f.control->mode);
    q.kappa = f.control->kappa;
    q.support = f.control->support;
    q.v_lin_mps = f.control->v_lin_mps;
    q.v_rot_radps = f.control->v_rot_radps;
    q.user_force_P = f.control->user_P.force_N;
    q.user_mz_Nm = f.control->user_P.torque_Nm.z();
    q.pref_W = f.control->pref_W;
  }
  q.has_operator = true;
  q.operator_force_W = f.operator_W.force_N;
  q.operator_phase = f.operator_phase;
  return q;
}

// --- OverlayBuilder ---

OverlayBuilder::OverlayBuilder(const mjModel* m, const OverlaySwitches& switches, std::string title)
    : switches_(switches), title_(std::move(title)) {
  base_body_ = mj_name2id(m, mjOBJ_BODY, "base");
  tcp_site_ = mj_name2id(m, mjOBJ_SITE, "tcp");
  if (base_body_ < 0 || tcp_site_ < 0) {
    throw InputError(
        "overlays need a body 'base' and a site 'tcp' in the model (see "
        "models/README.md)");
  }
}

void OverlayBuilder::AddTrailPoints(const mjData* d) {
  const double* pb = d->xpos + 3 * base_body_;
  const double* pt = d->site_xpos + 3 * tcp_site_;
  platform_trail_.Append(Eigen::Vector3d(pb[0], pb[1], kTrailHeight_m));
  tcp_trail_.Append(Eigen::Vector3d(pt[0], pt[1], kTrailHeight_m));
}

Overlay OverlayBuilder::Build(const mjData* d, const FrameQuantities& q) const {
  Overlay o;
  o.arrow_scale_m_per_unit = kArrowScale_m_per_N;
  o.show_arrows = switches_.arrows;
  o.show_markers = switches_.preferred;
  o.show_polylines = switches_.trails;
  o.show_text = switches_.text;
  const Eigen::Vector3d p_tcp_W(d->site_xpos + 3 * tcp_site_);
  const double* pb = d->xpos + 3 * base_body_;
  if (switches_.arrows) {
    // P turns with the platform's true yaw, as drawn (heading of the base body's x axis).
    const double* R = d->xmat + 9 * base_body_;
    const double yaw = std::atan2(R[3], R[0]);
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector3d& f = q.user_force_P;
    const Eigen::Vector3d user_W(c * f.x() - s * f.y(), s * f.x() + c * f.y(), f.z());
    // Both arrows start at the TCP, moved apart sideways (horizontally, across the first force;
    // across the platform's heading when that force is about vertical) so that neither hides
    // the other, from above or from the side.
    const Eigen::Vector3d& lead =
        q.has_operator && q.operator_force_W.norm() > 1e-6 ? q.operator_force_W : user_W;
    Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(lead);
    if (across.norm() < 0.2 * lead.norm() || across.norm() < 1e-9) across = {-s, c, 0.0};
    across.normalize();
    if (q.has_operator) {
      Arrow a;
      a.from_W = p_tcp_W + kArrowOffset_m * across;
      a.vector_W = q.operator_force_W;
      a.rgba = OverlayColours::kOperatorForce;
      o.arrows.push_back(a);
    }
    if (q.has_control) {
      Arrow a;
      a.from_W = p_tcp_W - kArrowOffset_m * across;
      a.vector_W = user_W;
      a.rgba = OverlayColours::kUserForce;
      o.arrows.push_back(a);
    }
  }
  if (switches_.preferred && q.has_control) {
    Marker m;
    m.pos_W = Eigen::Vector3d(q.pref_W.x(), q.pref_W.y(), 0.03);
    m.radius_m = 0.03;
    m.rgba = OverlayColours::kPreferredPoint;
    o.markers.push_back(m);
  }
  if (switches_.trails) {
    Polyline platform;
    platform.points_W = platform_trail_.points_W();
    platform.points_W.emplace_back(pb[0], pb[1], kTrailHeight_m);
    platform.rgba = OverlayColours::kPlatformTrail;
    platform.width_m = 0.02;
    Polyline tcp;
    tcp.points_W = tcp_trail_.points_W();
    tcp.points_W.emplace_back(p_tcp_W.x(), p_tcp_W.y(), kTrailHeight_m);
    tcp.rgba = OverlayColours::kTcpTrail;
    tcp.width_m = 0.02;
    o.polylines = {platform, tcp};
  }
  if (switches_.text) {
    // Fixed decimals, so that the panel does not jump from frame to frame; never "-0.000".
    if (!title_.empty()) o.text_lines.push_back(title_);
    o.text_lines.push_back("t      " + FormatFixed(q.t_s, 2) + " s");
    if (q.has_control) {
      o.text_lines.push_back("mode   " + ModeName(q.mode));
      if (q.mode >= 10 && q.mode <= 17)
        o.text_lines.push_back("support " + FormatFixed(100.0 * q.support, 0) + " %");
      o.text_lines.push_back("kappa  " + FormatFixed(q.kappa, 2));
      o.text_lines.push_back("v_lin  " + FormatFixed(q.v_lin_mps, 3) + " m/s");
      o.text_lines.push_back("v_rot  " + FormatFixed(q.v_rot_radps, 3) + " rad/s");
    }
    // Arrow labels at the TCP would overlap: the magnitudes go here, the colours in the legend.
    if (switches_.arrows && q.has_operator)
      o.text_lines.push_back("F_op   " + FormatFixed(q.operator_force_W.norm(), 1) + " N");
    if (switches_.arrows && q.has_control) {
      o.text_lines.push_back("F_user " + FormatFixed(q.user_force_P.norm(), 1) + " N");
      // The turning moment of the symbol (Figure 5b): kappa follows F_y M_z.
      o.text_lines.push_back("M_z    " + FormatFixed(q.user_mz_Nm, 2) + " N m");
    }
    if (q.operator_phase >= 0)
      o.text_lines.push_back(std::string("worker ") +
                             op::SidewaysWorker::PhaseName(q.operator_phase));
    if (switches_.arrows && q.has_operator)
      o.legend.push_back({"F_op: operator force", OverlayColours::kOperatorForce});
    if (switches_.arrows && q.has_control)
      o.legend.push_back({"F_user: estimated user force", OverlayColours::kUserForce});
    if (switches_.preferred && q.has_control)
      o.legend.push_back({"preferred point", OverlayColours::kPreferredPoint});
    if (switches_.trails) {
      o.legend.push_back({"platform trail", OverlayColours::kPlatformTrail});
      o.legend.push_back({"TCP trail", OverlayColours::kTcpTrail});
    }
    o.scale_bar_m = kScaleBar_m;
  }
  return o;
}

// --- RunRecorder ---

RunRecorder::RunRecorder(const RecorderOptions& options, double timestep_s) : options_(options) {
  const RenderSettings& r = options.render;
  if (options.video_path.empty() && options.frames_dir.empty())
    throw InputError("RunRecorder: neither a video path nor a frames directory");
  if (r.width < 16 || r.width > 3840 || r.height < 16 || r.height > 2160 || r.width % 2 != 0 ||
      r.height % 2 != 0) {
    throw InputError("--size", 0, "",
                     std::to_string(r.width) + "x" + std::to_string(r.height) +
                         ": expected an even width in [16, 3840] and an even height in [16, "
                         "2160] (H.264 in yuv420p needs even sizes)");
  }
  if (!(options.fps > 0) || options.fps > 1000) {
    throw InputError("--fps", 0, "",
                     std::to_string(options.fps) + ": expected a number in (0, 1000]");
  }
  video_timing_ = options.video_period_ticks > 0
                      ? FrameTimingForPeriod(options.video_period_ticks, timestep_s)
                      : FrameTimingFor(options.fps, timestep_s);
  if (!options.frames_dir.empty()) {
    if (!(options.every_s > 0)) {
      throw InputError("--every", 0, "",
                       std::to_string(options.every_s) + ": expected seconds > 0");
    }
    still_timing_ = FrameTimingFor(1.0 / options.every_s, timestep_s);
    stills_ = std::make_unique<PngWriter>(options.frames_dir, r.width, r.height);
  }
  if (!options.video_path.empty()) {
    partial_video_path_ = PartialName(options.video_path);
    // Only a file is replaced: a directory (even an empty one) or a device given as the video is
    // refused, never removed.
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(options.video_path, ec);
    const bool trailing_slash = options.video_path.back() == '/';
    if (trailing_slash || fs::is_directory(st) ||
        (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_symlink(st))) {
      throw InputError(
          "--video", 0, "",
          options.video_path +
              (trailing_slash || fs::is_directory(st) ? ": is a directory"
                                                      : ": not a regular file") +
              "; give the video's file name, e.g. " +
              (fs::path(options.video_path) / "video.mp4").lexically_normal().string());
    }
    // A stale video of an earlier run must not pass for this one's.
    fs::remove(options.video_path);
    fs::remove(partial_video_path_);
    const fs::path parent = fs::path(options.video_path).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    VideoSettings vs;
    vs.width = r.width;
    vs.height = r.height;
    vs.fps = video_timing_.rate_num;
    vs.fps_den = video_timing_.rate_den;
    const QualityPreset preset = QualityPreset::For(r.quality);
    vs.preset = preset.x264_preset;
    vs.crf = preset.x264_crf;
    vs.threads = preset.x264_threads;
    encoder_ = std::make_unique<VideoEncoder>(partial_video_path_, vs);
  }
}

RunRecorder::~RunRecorder() = default;

std::int64_t RunRecorder::callback_period_ticks() const {
  if (encoder_ && stills_) return std::gcd(video_timing_.period_ticks, still_timing_.period_ticks);
  return encoder_ ? video_timing_.period_ticks : still_timing_.period_ticks;
}

void RunRecorder::OnFrame(const runner::FrameContext& f) {
  const bool video = encoder_ && f.tick % video_timing_.period_ticks == 0;
  const bool still = stills_ && f.tick % still_timing_.period_ticks == 0;
  AddState(f.sim->model(), f.sim->data(), QuantitiesFrom(f), video, still);
}

void RunRecorder::AddState(const mjModel* m, const mjData* d, const FrameQuantities& q,
                           bool video_frame, bool still) {
  if (finished_) throw RunError("RunRecorder::AddState after Finish()");
  if (!renderer_) {
    CheckCamera(m, options_.render.camera);
    overlay_ = std::make_unique<OverlayBuilder>(m, options_.overlays, options_.title);
    renderer_ = std::make_unique<SceneRenderer>(m, options_.render);
    model_ = m;
  } else if (m != model_) {
    throw InputError("RunRecorder: frames of another model");
  }
  overlay_->AddTrailPoints(d);
  video_frame = video_frame && encoder_ != nullptr;
  still = still && stills_ != nullptr;
  if (!video_frame && !still) return;
  const auto t0 = std::chrono::steady_clock::now();
  Overlay overlay = overlay_->Build(d, q);
  if (options_.scan_overlay) {
    // Dots of 2 px at 640 px wide, one more per 640 px.
    const float size_px = 1.0f + static_cast<float>(std::max(1, options_.render.width / 640));
    options_.scan_overlay->AddTo(q.t_s, options_.overlays.text, size_px, &overlay);
  }
  renderer_->Render(d, overlay, &rgb_);
  dropped_geoms_ = std::max(dropped_geoms_, renderer_->dropped_overlay_geoms());
  if (video_frame) encoder_->AddFrame(rgb_);
  if (still) stills_->Write(rgb_);
  render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void RunRecorder::Finish(bool complete) {
  if (finished_) return;
  finished_ = true;
  if (!encoder_) return;
  try {
    video_frames_ = encoder_->frames_written();
    if (video_frames_ == 0) {
      encoder_.reset();  // removes the partial file
      error_ = "no video frame was rendered";
      return;
    }
    encoder_->Finish();  // now a complete file at partial_video_path_
    encoder_.reset();
    if (!options_.audio_path.empty() && fs::exists(options_.audio_path)) {
      // The sound of the run as the video's audio track: muxed into a second partial file, which
      // then replaces the first.
      const std::string with_audio = partial_video_path_ + ".audio.mp4";
      MuxAudioTrack(partial_video_path_, options_.audio_path, with_audio);
      fs::rename(with_audio, partial_video_path_);
      audio_muxed_ = true;
    }
    if (complete) {
      fs::rename(partial_video_path_, options_.video_path);
      video_written_ = options_.video_path;
    } else {
      video_written_ = partial_video_path_;
    }
  } catch (const std::exception& e) {
    encoder_.reset();
    error_ = e.what();
  }
}

}  // namespace clever::render
