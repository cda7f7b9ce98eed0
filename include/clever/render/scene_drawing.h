#pragma once
/// The parts of drawing one frame that the off-screen renderer (scene_renderer.h) and the live
/// window (clever/view) share: the camera a CameraMode places, the rendering context made from a
/// model copy with a quality preset, the overlay's geoms and its 2D panels. The mjr_* calls need
/// the caller's OpenGL context to be current.
#include <mujoco/mujoco.h>

#include "clever/render/overlay.h"
#include "clever/render/quality_preset.h"
#include "clever/render/scene_renderer.h"

namespace clever::render {

/// Distance of the Top camera above its target; the narrow frustum makes the view nearly
/// orthographic.
inline constexpr double kTopCameraDistance_m = 40.0;

/// Sets up `camera` for `mode` on model `m` and returns the body a Follow or Top camera tracks
/// (-1: none). Throws clever::InputError for an unknown camera or body name, or a Follow camera
/// without a body.
int InitCamera(const mjModel* m, const CameraMode& mode, mjvCamera* camera);
/// Places a Follow or Top camera on the tracked body at the instant of `d` (a Named one stays).
void PlaceCamera(const mjModel* m, const mjData* d, const CameraMode& mode, int tracked_body,
                 mjvCamera* camera);
/// The Top camera's narrow frustum, on the scene's cameras after mjv_updateScene (no-op for the
/// other kinds).
void ApplyTopFrustum(const CameraMode& mode, mjvScene* scene);
/// Image pixels per metre on the floor for the Top camera at an image `height_px`; 0 otherwise.
double TopPixelsPerMetre(const CameraMode& mode, int height_px);

/// mjr_makeContext for `m` with the preset's multisampling, shadow map, tessellation and floor
/// grid, and an off-screen buffer of exactly width x height, made from a throw-away copy of the
/// model (nothing made refers to it later). std::runtime_error when the copy fails.
void MakeRenderContext(const mjModel* m, const QualityPreset& preset, int width, int height,
                       int font_scale, mjrContext* context);

/// Adds the overlay's arrows, polylines and markers to `scene` as decor geoms; returns how many
/// did not fit (the scene was full).
int AddOverlayGeoms(const Overlay& overlay, mjvScene* scene);
/// Draws the text panel (top left), the colour legend (top right) and, with top_px_per_m > 0, the
/// scale bar (bottom right) over `viewport`, when overlay.show_text.
void DrawOverlayPanels(const Overlay& overlay, const mjrRect& viewport, double top_px_per_m,
                       const mjrContext& context);

}  // namespace clever::render
