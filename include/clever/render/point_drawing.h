#pragma once
/// Point sets of an Overlay (laser scans, a model placed by ICP) drawn with OpenGL after
/// mjr_render, through the camera the scene was rendered with: as many points as there are cost
/// about nothing under llvmpipe (a decor geom a point would cost about 3.6 us each). Needs the
/// OpenGL context mjr_render drew into to be current, and the frame buffer's depth from it.
#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "clever/render/overlay.h"

namespace clever::render {

/// How far each point is drawn towards the camera, so that a point measured on a surface is not
/// hidden by that surface's own depth (laser noise is 5 mm).
inline constexpr double kPointLift_m = 0.01;

/// The 4x4 column-major matrices mjr_render (MuJoCo 2.2) sets for `scene` in `viewport`: the
/// projection of the averaged stereo camera with the viewport's aspect (glFrustum), and the view
/// (look-at from the camera's pos along forward, up). The scene's model transformation
/// (enabletransform) is not applied: the renderers here never set it.
Eigen::Matrix4d SceneProjection(const mjvScene& scene, const mjrRect& viewport);
Eigen::Matrix4d SceneView(const mjvScene& scene);

/// Draws overlay.point_sets (when overlay.show_points) over what mjr_render drew in `viewport`,
/// depth-tested against it, unlit, then restores the OpenGL state it changed.
void DrawOverlayPoints(const Overlay& overlay, const mjvScene& scene, const mjrRect& viewport);

}  // namespace clever::render
