#pragma once
/// Renders a MuJoCo model's state, plus an Overlay, to RGB pixels off-screen (OSMesa, no display).
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

#include "clever/render/offscreen_context.h"
#include "clever/render/overlay.h"
#include "clever/render/quality_preset.h"

namespace clever::render {

/// Where the camera is. Build one with Named(), Follow() or Top().
struct CameraMode {
  enum class Kind { kNamed, kFollow, kTop };
  Kind kind = Kind::kFollow;
  std::string name;  ///< kNamed: a <camera> of the model. kFollow, kTop: the body followed ("" in
                     ///< kTop: none).
  double distance_m = 2.3;       ///< kFollow: from the look-at point.
  double elevation_deg = -22.0;  ///< kFollow: negative looks down.
  /// kFollow: where the camera looks from, as the direction of its view turned from the body's
  /// heading (0: from behind, along the heading; -130: from ahead and to the left of the body,
  /// so the arm, which is at the front, is not behind the mast).
  double azimuth_offset_deg = -130.0;
  double lookat_forward_m = 0.55;  ///< kFollow, kTop: look-at point ahead of the body's origin
  double lookat_height_m = 0.6;    ///< kFollow: look-at point above the body's origin
  double half_extent_m =
      1.5;  ///< kTop: half of the world height seen (the width follows the aspect).

  /// A camera defined in the model.
  static CameraMode Named(std::string camera_name);
  /// Obliquely from ahead and to the left of the body, above it, turning with its yaw.
  static CameraMode Follow(std::string body_name = "base");
  /// Straight down from far away with a narrow field of view (almost orthographic); world x to the
  /// right, world y up in the image. Centred lookat_forward_m ahead of the body (between platform
  /// and arm), or on the model's centre when body_name is "".
  static CameraMode Top(std::string body_name = "base");
};

struct RenderSettings {
  int width = 640;
  int height = 480;
  Quality quality = Quality::kDraft;
  CameraMode camera = CameraMode::Follow();
  int max_overlay_geoms = 4000;  ///< Room in the scene for arrows, trail segments and markers.
};

/// Owns the MuJoCo visualisation state (mjvScene, mjrContext, mjvOption, mjvCamera) and an
/// OffscreenContext for one model. The model must outlive the renderer.
///
/// The model's `<visual><global offwidth offheight/>` may differ from the requested size: the
/// renderer builds its off-screen buffer from a copy of the model whose offwidth/offheight are
/// set to the requested size (MuJoCo 2.2 would fill only the lower-left corner of a smaller one,
/// and clear all of a larger one every frame).
class SceneRenderer {
 public:
  /// Throws clever::InputError for a bad size or an unknown camera or body name.
  SceneRenderer(const mjModel* model, const RenderSettings& settings);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Builds the scene from `data` (positions must be current: mj_forward or mj_step ran), adds the
  /// overlay and writes width*height*3 bytes of RGB, top row first, into `rgb_top_down`.
  void Render(const mjData* data, const Overlay& overlay, std::vector<std::uint8_t>* rgb_top_down);

  /// For benchmarks: mjr_render and mjr_readPixels of the scene the last Render() built, nothing
  /// else (rows stay bottom-up).
  void RenderLastSceneOnly(std::vector<std::uint8_t>* rgb_bottom_up);

  [[nodiscard]] int width() const { return settings_.width; }
  [[nodiscard]] int height() const { return settings_.height; }
  /// Size of the off-screen buffer actually made (at least width() x height()).
  [[nodiscard]] int buffer_width() const { return context_.offWidth; }
  [[nodiscard]] int buffer_height() const { return context_.offHeight; }
  /// Overlay geoms left out of the last frame because the scene was full.
  [[nodiscard]] int dropped_overlay_geoms() const { return dropped_geoms_; }
  /// Image pixels per metre on the floor for the top camera (its view is nearly orthographic);
  /// 0 for the other cameras.
  [[nodiscard]] double top_pixels_per_m() const;

 private:
  const mjModel* model_;
  RenderSettings settings_;
  OffscreenContext gl_;
  int tracked_body_ = -1;
  int dropped_geoms_ = 0;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  mjvPerturb perturb_;
  QualityPreset preset_;
  std::vector<std::uint8_t> rows_bottom_up_;
};

}  // namespace clever::render
