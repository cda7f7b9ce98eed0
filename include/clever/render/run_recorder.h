#pragma once
/// Turns a run into a video and/or PNG stills: frame timing on the physics tick grid, the overlays
/// (wrench arrows, preferred point, floor trails, text panel) and the renderer and encoder. Used
/// live, through runner::RunOptions::on_frame, and in replay (clever/render/replay.h).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "clever/render/floor_trail.h"
#include "clever/render/overlay.h"
#include "clever/render/png_writer.h"
#include "clever/render/scan_overlay.h"
#include "clever/render/scene_renderer.h"
#include "clever/render/video_encoder.h"
#include "clever/runner/runner.h"

namespace clever::render {

/// A frame rate realised on the physics tick grid: one frame every `period_ticks` ticks, so the
/// exact rate is rate_num / rate_den frames/s (e.g. 30 fps at 1 ms: 33 ticks, 1000/33 = 30.30).
struct FrameTiming {
  std::int64_t period_ticks = 1;
  int rate_num = 1;
  int rate_den = 1;
  [[nodiscard]] double effective_fps() const { return static_cast<double>(rate_num) / rate_den; }
};

/// One frame every round(1 / (fps * timestep_s)) ticks, at least 1: the nearest whole number of
/// ticks, never an error (the caller reports effective_fps()). Throws clever::InputError for
/// fps <= 0 or timestep_s <= 0.
FrameTiming FrameTimingFor(double fps, double timestep_s);
/// The same for a given period (e.g. a recording's).
FrameTiming FrameTimingForPeriod(std::int64_t period_ticks, double timestep_s);

/// "follow" and "top" follow body `base`; any other name is a <camera> of the model.
CameraMode CameraFromName(const std::string& name);
/// Throws clever::InputError naming the model's cameras when `camera` is not in `m`.
void CheckCamera(const mjModel* m, const CameraMode& camera);
/// "draft", "high" or "best"; throws clever::InputError otherwise.
Quality QualityFromName(const std::string& name);

/// What the overlays show besides the model's state, all in W except user_force_P.
struct FrameQuantities {
  double t_s = 0.0;
  bool has_control = false;  ///< false: the controller values below are unknown
  int mode = 0;              ///< 0 hold, 1 guidance, 2 shunting, 3 calibration, 10-17 hand-over
  double support = 0.0;      ///< the hand-over's supported fraction (the `support` column)
  double kappa = 0.0;
  double v_lin_mps = 0.0;
  double v_rot_radps = 0.0;
  Eigen::Vector3d user_force_P = Eigen::Vector3d::Zero();  ///< estimated user force, platform frame
  double user_mz_Nm = 0.0;  ///< estimated user moment about the TCP's vertical (P z)
  int operator_phase = -1;  ///< the sideways worker's phase code (-1: none active)
  Eigen::Vector2d pref_W = Eigen::Vector2d::Zero();  ///< preferred point, x-y
  bool has_operator = false;
  Eigen::Vector3d operator_force_W = Eigen::Vector3d::Zero();  ///< the hand's force on the TCP
};

/// The quantities of a live frame.
FrameQuantities QuantitiesFrom(const runner::FrameContext& f);

/// "hold", "guidance", "shunting", "calibration", "teach: robot drives" (4), "replay" (5),
/// "hand-over: wait" (10-17), or "mode N".
std::string ModeName(int mode);

struct OverlaySwitches {
  bool arrows = true;     ///< operator (red) and estimated user (green) force, from beside the
                          ///< TCP
  bool preferred = true;  ///< magenta sphere on the floor at the preferred point
  bool trails = true;     ///< platform reference point (blue) and TCP (cyan) on the floor
  bool text = true;       ///< scenario, time, mode, kappa, velocities, forces; the colour legend;
                          ///< the scale bar of the top camera
};

/// The overlays' colours, one per kind (none of them the laser's yellow or the floor's grey).
struct OverlayColours {
  static constexpr Rgba kOperatorForce{0.95f, 0.12f, 0.10f, 1.0f};
  static constexpr Rgba kUserForce{0.10f, 0.80f, 0.20f, 1.0f};
  static constexpr Rgba kPreferredPoint{0.90f, 0.10f, 0.90f, 1.0f};
  static constexpr Rgba kPlatformTrail{0.05f, 0.15f, 0.85f, 1.0f};
  static constexpr Rgba kTcpTrail{0.00f, 0.85f, 0.90f, 1.0f};
};

/// Builds each frame's Overlay and keeps the trails between frames. Positions come from `data`
/// (body `base` origin, site `tcp`), which must be current (after mj_step or mj_forward).
class OverlayBuilder {
 public:
  /// Throws clever::InputError when the model has no body `base` or site `tcp`. `title` (the
  /// scenario's name) heads the text panel.
  OverlayBuilder(const mjModel* m, const OverlaySwitches& switches, std::string title = "");

  /// Extends the trails with the current platform and TCP positions on the floor (FloorTrail:
  /// simplified within 2 mm, at most 1500 points).
  void AddTrailPoints(const mjData* d);
  Overlay Build(const mjData* d, const FrameQuantities& q) const;

  static constexpr double kArrowScale_m_per_N = 0.02;  ///< 25 N: a 0.5 m arrow
  static constexpr double kTrailHeight_m = 0.005;
  static constexpr double kScaleBar_m = 0.5;  ///< the top camera's scale bar
  /// Each force arrow starts this far to one side of the TCP, so that two parallel ones both show.
  static constexpr double kArrowOffset_m = 0.035;

 private:
  OverlaySwitches switches_;
  std::string title_;
  int base_body_ = -1;
  int tcp_site_ = -1;
  FloorTrail platform_trail_;
  FloorTrail tcp_trail_;
};

struct RecorderOptions {
  std::string video_path;               ///< "" for no video
  std::string frames_dir;               ///< "" for no stills
  double every_s = 1.0;                 ///< stills: one every this many simulated seconds
  double fps = 30.0;                    ///< video: requested frame rate
  std::int64_t video_period_ticks = 0;  ///< when > 0: the video's period, instead of from fps
  RenderSettings render;                ///< size, quality, camera
  OverlaySwitches overlays;
  std::string title;  ///< heads the text panel: the scenario's name
  /// A WAV of the run (the hand-over's audio.wav), muxed as the video's audio track at Finish()
  /// when the file exists then; "" for none.
  std::string audio_path;
  /// The run's scan points (and the localised model) drawn as they were measured; null: none.
  std::shared_ptr<const ScanOverlay> scan_overlay;
};

/// Owns the SceneRenderer (made at the first frame, from the model it is given) and the
/// VideoEncoder and/or PngWriter. The video is encoded into `STEM.partial.EXT` (e.g.
/// video.partial.mp4) and renamed to the requested path only when Finish(true) is called, so a
/// failed run leaves a playable video under a name that says it is partial, never one that looks
/// complete; stale files of both names are removed at construction.
class RunRecorder {
 public:
  /// Throws clever::InputError for bad options (nothing to write, odd or out-of-range size,
  /// fps or every_s not positive), std::runtime_error when ffmpeg cannot be started.
  RunRecorder(const RecorderOptions& options, double timestep_s);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  [[nodiscard]] const FrameTiming& video_timing() const { return video_timing_; }
  [[nodiscard]] const FrameTiming& still_timing() const { return still_timing_; }
  [[nodiscard]] bool has_video() const { return encoder_ != nullptr; }
  [[nodiscard]] bool has_stills() const { return stills_ != nullptr; }
  /// Period for runner::RunOptions::frame_period_ticks: the gcd of the video and still periods.
  [[nodiscard]] std::int64_t callback_period_ticks() const;

  /// Live use (runner::RunOptions::on_frame): renders when a video frame or a still is due at
  /// f.tick.
  void OnFrame(const runner::FrameContext& f);
  /// Any source: the state at `tick` (positions current in `d`). Extends the trails, then renders
  /// and writes a video frame and/or a still as asked.
  void AddState(const mjModel* m, const mjData* d, const FrameQuantities& q, bool video_frame,
                bool still);
  /// Finishes (complete) or keeps as partial (not complete) the video. Never throws: an error is
  /// kept in error(). Further calls do nothing.
  void Finish(bool complete);

  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] int video_frames() const {
    return encoder_ ? encoder_->frames_written() : video_frames_;
  }
  [[nodiscard]] int stills_written() const { return stills_ ? stills_->frames_written() : 0; }
  /// Where the video is after Finish(): the requested path, or the partial one ("" without video).
  [[nodiscard]] const std::string& video_written_path() const { return video_written_; }
  /// Whether Finish() muxed RecorderOptions::audio_path into the video.
  [[nodiscard]] bool audio_muxed() const { return audio_muxed_; }
  [[nodiscard]] const std::string& partial_video_path() const { return partial_video_path_; }
  [[nodiscard]] double render_seconds() const { return render_s_; }
  [[nodiscard]] int dropped_overlay_geoms() const { return dropped_geoms_; }

 private:
  RecorderOptions options_;
  FrameTiming video_timing_;
  FrameTiming still_timing_;
  std::string partial_video_path_;
  std::string video_written_;
  std::unique_ptr<VideoEncoder> encoder_;
  std::unique_ptr<PngWriter> stills_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<OverlayBuilder> overlay_;
  const mjModel* model_ = nullptr;
  std::vector<std::uint8_t> rgb_;
  double render_s_ = 0.0;
  int video_frames_ = 0;
  bool audio_muxed_ = false;
  int dropped_geoms_ = 0;
  bool finished_ = false;
  std::string error_;
};

}  // namespace clever::render
