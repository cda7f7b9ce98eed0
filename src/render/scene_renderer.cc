#include "clever/render/scene_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

#include "clever/core/error.h"
#include "clever/render/point_drawing.h"
#include "clever/render/scene_drawing.h"

namespace clever::render {

CameraMode CameraMode::Named(std::string camera_name) {
  CameraMode c;
  c.kind = Kind::kNamed;
  c.name = std::move(camera_name);
  return c;
}

CameraMode CameraMode::Follow(std::string body_name) {
  CameraMode c;
  c.kind = Kind::kFollow;
  c.name = std::move(body_name);
  return c;
}

CameraMode CameraMode::Top(std::string body_name) {
  CameraMode c;
  c.kind = Kind::kTop;
  c.name = std::move(body_name);
  return c;
}

SceneRenderer::SceneRenderer(const mjModel* model, const RenderSettings& settings)
    : model_(model),
      settings_(settings),
      gl_(settings.width, settings.height),
      preset_(QualityPreset::For(settings.quality)) {
  if (model == nullptr) throw InputError("SceneRenderer: the model is null");
  if (settings.max_overlay_geoms < 0) {
    throw InputError("SceneRenderer: max_overlay_geoms is " +
                     std::to_string(settings.max_overlay_geoms) + ", expected >= 0");
  }
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_defaultPerturb(&perturb_);

  tracked_body_ = InitCamera(model, settings.camera, &camera_);

  const int font = settings.width >= 1200 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  MakeRenderContext(model, preset_, settings.width, settings.height, font, &context_);

  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    throw std::runtime_error(
        "SceneRenderer: MuJoCo could not make its off-screen framebuffer current");
  }
  if (context_.offWidth < settings.width || context_.offHeight < settings.height) {
    const std::string made =
        std::to_string(context_.offWidth) + "x" + std::to_string(context_.offHeight);
    mjr_freeContext(&context_);
    throw std::runtime_error("SceneRenderer: off-screen buffer is " + made +
                             ", smaller than the requested " + std::to_string(settings.width) +
                             "x" + std::to_string(settings.height));
  }

  mjv_makeScene(model, &scene_,
                model->ngeom + model->nsite + model->njnt + 200 + settings.max_overlay_geoms);
  scene_.flags[mjRND_SHADOW] = preset_.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = preset_.reflections ? 1 : 0;
  rows_bottom_up_.resize(static_cast<std::size_t>(settings.width) *
                         static_cast<std::size_t>(settings.height) * 3);
}

SceneRenderer::~SceneRenderer() {
  gl_.MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::Render(const mjData* data, const Overlay& overlay,
                           std::vector<std::uint8_t>* rgb_top_down) {
  if (data == nullptr || rgb_top_down == nullptr)
    throw InputError("SceneRenderer::Render: null data or output");
  gl_.MakeCurrent();
  PlaceCamera(model_, data, settings_.camera, tracked_body_, &camera_);
  // mjv_updateScene takes a non-const mjData only for scratch use of its stack; the state is not
  // changed. Cameras and lights are of the data's instant without a call here: mj_step1's
  // position stage (mj_fwdPosition) runs mj_camlight, as does the replay's mj_forward.
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, &perturb_, &camera_, mjCAT_ALL,
                  &scene_);
  ApplyTopFrustum(settings_.camera, &scene_);
  dropped_geoms_ = AddOverlayGeoms(overlay, &scene_);

  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  mjr_render(viewport, &scene_, &context_);
  DrawOverlayPoints(overlay, scene_, viewport);
  DrawOverlayPanels(overlay, viewport, top_pixels_per_m(), context_);
  mjr_readPixels(rows_bottom_up_.data(), nullptr, viewport, &context_);

  const std::size_t row = static_cast<std::size_t>(settings_.width) * 3;
  const std::size_t h = static_cast<std::size_t>(settings_.height);
  rgb_top_down->resize(row * h);
  for (std::size_t y = 0; y < h; ++y) {
    std::memcpy(rgb_top_down->data() + y * row, rows_bottom_up_.data() + (h - 1 - y) * row, row);
  }
}

double SceneRenderer::top_pixels_per_m() const {
  return TopPixelsPerMetre(settings_.camera, settings_.height);
}

void SceneRenderer::RenderLastSceneOnly(std::vector<std::uint8_t>* rgb_bottom_up) {
  gl_.MakeCurrent();
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  rgb_bottom_up->resize(static_cast<std::size_t>(settings_.width) *
                        static_cast<std::size_t>(settings_.height) * 3);
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_bottom_up->data(), nullptr, viewport, &context_);
}

}  // namespace clever::render
