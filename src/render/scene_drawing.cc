#include "clever/render/scene_drawing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "clever/core/error.h"
#include "clever/core/number_format.h"

namespace clever::render {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

void SetRgba(mjvGeom* g, const Rgba& rgba) {
  for (int i = 0; i < 4; ++i) g->rgba[i] = rgba[static_cast<std::size_t>(i)];
}

/// The next free geom of the scene, initialised as an overlay decor; nullptr (and one more
/// dropped) when the scene is full.
mjvGeom* NextGeom(mjvScene* scene, int* dropped) {
  if (scene->ngeom >= scene->maxgeom) {
    ++*dropped;
    return nullptr;
  }
  mjvGeom* g = scene->geoms + scene->ngeom++;
  mjv_initGeom(g, mjGEOM_SPHERE, nullptr, nullptr, nullptr, nullptr);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->emission = 0.3f;  // overlay colours stay recognisable in shade
  g->specular = 0.2f;
  return g;
}

}  // namespace

int AddOverlayGeoms(const Overlay& overlay, mjvScene* scene) {
  int dropped = 0;
  if (overlay.show_arrows) {
    for (const Arrow& a : overlay.arrows) {
      const Eigen::Vector3d to = a.from_W + overlay.arrow_scale_m_per_unit * a.vector_W;
      if ((to - a.from_W).norm() < 1e-3) continue;
      mjvGeom* g = NextGeom(scene, &dropped);
      if (g == nullptr) continue;
      mjv_makeConnector(g, mjGEOM_ARROW, overlay.arrow_width_m, a.from_W.x(), a.from_W.y(),
                        a.from_W.z(), to.x(), to.y(), to.z());
      SetRgba(g, a.rgba);
      std::strncpy(g->label, a.label.c_str(), sizeof(g->label) - 1);
      g->label[sizeof(g->label) - 1] = '\0';
    }
  }
  if (overlay.show_polylines) {
    for (const Polyline& line : overlay.polylines) {
      for (std::size_t i = 1; i < line.points_W.size(); ++i) {
        const Eigen::Vector3d& p = line.points_W[i - 1];
        const Eigen::Vector3d& q = line.points_W[i];
        if ((q - p).norm() < 1e-9) continue;
        mjvGeom* g = NextGeom(scene, &dropped);
        if (g == nullptr) continue;
        // A flat box along the segment (12 triangles; a capsule has about 1000, which made long
        // trails cost as much as the scene under llvmpipe). Local x along the segment, z as close
        // to world up as the segment allows.
        const Eigen::Vector3d x = (q - p).normalized();
        const Eigen::Vector3d up =
            std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d y = up.cross(x).normalized();
        const Eigen::Vector3d z = x.cross(y);
        const Eigen::Vector3d c = 0.5 * (p + q);
        const double half_width = 0.5 * line.width_m;
        const mjtNum size[3] = {0.5 * (q - p).norm() + half_width, half_width, 0.25 * half_width};
        const mjtNum pos[3] = {c.x(), c.y(), c.z()};
        const mjtNum mat[9] = {x.x(), y.x(), z.x(), x.y(), y.y(), z.y(), x.z(), y.z(), z.z()};
        const float rgba[4] = {line.rgba[0], line.rgba[1], line.rgba[2], line.rgba[3]};
        mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba);
        g->category = mjCAT_DECOR;
        g->emission = 0.3f;
      }
    }
  }
  if (overlay.show_markers) {
    for (const Marker& m : overlay.markers) {
      mjvGeom* g = NextGeom(scene, &dropped);
      if (g == nullptr) continue;
      const mjtNum size[3] = {m.radius_m, m.radius_m, m.radius_m};
      const mjtNum pos[3] = {m.pos_W.x(), m.pos_W.y(), m.pos_W.z()};
      const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      const float rgba[4] = {m.rgba[0], m.rgba[1], m.rgba[2], m.rgba[3]};
      mjv_initGeom(g, mjGEOM_SPHERE, size, pos, mat, rgba);
      g->category = mjCAT_DECOR;
      g->emission = 0.3f;
    }
  }
  return dropped;
}

int InitCamera(const mjModel* m, const CameraMode& cam, mjvCamera* camera) {
  mjv_defaultFreeCamera(m, camera);
  if (cam.kind == CameraMode::Kind::kNamed) {
    const int id = mj_name2id(m, mjOBJ_CAMERA, cam.name.c_str());
    if (id < 0) throw InputError("SceneRenderer: the model has no camera named '" + cam.name + "'");
    camera->type = mjCAMERA_FIXED;
    camera->fixedcamid = id;
    return -1;
  }
  if (cam.name.empty()) {
    if (cam.kind == CameraMode::Kind::kFollow)
      throw InputError("SceneRenderer: the follow camera needs a body name");
    return -1;
  }
  const int body = mj_name2id(m, mjOBJ_BODY, cam.name.c_str());
  if (body < 0) {
    throw InputError("SceneRenderer: the model has no body named '" + cam.name + "' for the " +
                     (cam.kind == CameraMode::Kind::kFollow ? "follow" : "top") + " camera");
  }
  return body;
}

void PlaceCamera(const mjModel* m, const mjData* d, const CameraMode& cam, int tracked_body,
                 mjvCamera* camera) {
  if (cam.kind == CameraMode::Kind::kNamed) return;
  double target[3] = {m->stat.center[0], m->stat.center[1], 0.0};
  double yaw_rad = 0.0;
  if (tracked_body >= 0) {
    const double* p = d->xpos + 3 * tracked_body;
    const double* R = d->xmat + 9 * tracked_body;
    target[0] = p[0];
    target[1] = p[1];
    target[2] = p[2];
    yaw_rad = std::atan2(R[3], R[0]);  // heading of the body's x axis in the world x-y plane
  }
  camera->type = mjCAMERA_FREE;
  if (cam.kind == CameraMode::Kind::kFollow) {
    camera->lookat[0] = target[0] + cam.lookat_forward_m * std::cos(yaw_rad);
    camera->lookat[1] = target[1] + cam.lookat_forward_m * std::sin(yaw_rad);
    camera->lookat[2] = target[2] + cam.lookat_height_m;
    camera->distance = cam.distance_m;
    // The camera's view direction: the body's heading turned by the offset.
    camera->azimuth = yaw_rad * kRadToDeg + cam.azimuth_offset_deg;
    camera->elevation = cam.elevation_deg;
  } else {
    camera->lookat[0] = target[0] + cam.lookat_forward_m * std::cos(yaw_rad);
    camera->lookat[1] = target[1] + cam.lookat_forward_m * std::sin(yaw_rad);
    camera->lookat[2] = 0.0;
    camera->distance = kTopCameraDistance_m;
    camera->azimuth = 90.0;  // with elevation -90: image up is world +y, image right is world +x
    camera->elevation = -90.0;
  }
}

void ApplyTopFrustum(const CameraMode& mode, mjvScene* scene) {
  if (mode.kind != CameraMode::Kind::kTop) return;
  for (mjvGLCamera& c : scene->camera) {
    const double near = 0.5 * kTopCameraDistance_m;
    c.frustum_near = static_cast<float>(near);
    c.frustum_far = static_cast<float>(1.5 * kTopCameraDistance_m);
    c.frustum_center = 0.0f;
    c.frustum_top = static_cast<float>(near * mode.half_extent_m / kTopCameraDistance_m);
    c.frustum_bottom = -c.frustum_top;
  }
}

double TopPixelsPerMetre(const CameraMode& mode, int height_px) {
  if (mode.kind != CameraMode::Kind::kTop) return 0.0;
  return height_px / (2.0 * mode.half_extent_m);
}

void MakeRenderContext(const mjModel* model, const QualityPreset& preset, int width, int height,
                       int font_scale, mjrContext* context) {
  // The off-screen buffer's size and multisampling come from the model's visual settings, so they
  // are set on a throw-away copy of the model; nothing made by mjr_makeContext refers to the copy
  // later.
  std::unique_ptr<mjModel, ModelDeleter> copy(mj_copyModel(nullptr, model));
  if (!copy) throw std::runtime_error("MakeRenderContext: mj_copyModel failed");
  // Exactly the requested size: a larger buffer (the hall asks for 1920x1080) is cleared whole
  // every frame, a smaller one would be filled only in its lower-left corner.
  copy->vis.global.offwidth = width;
  copy->vis.global.offheight = height;
  // Multisampling, the shadow map and the tessellation of round geoms are fixed when the context
  // is made.
  copy->vis.quality.offsamples = preset.multisamples;
  copy->vis.quality.shadowsize = preset.shadow_map_px;
  copy->vis.quality.numslices = preset.slices;
  copy->vis.quality.numstacks = preset.stacks;
  // mjr_makeContext draws each plane geom into a display list as a grid of quads of size[2] (the
  // hall floor: 0.1 m, 24,000 quads). Lighting is per vertex, so a coarser grid only blurs
  // spot-light circles on the floor.
  for (int i = 0; i < copy->ngeom; ++i) {
    mjtNum* size = copy->geom_size + 3 * i;
    if (copy->geom_type[i] == mjGEOM_PLANE && size[0] > 0 && size[1] > 0) {
      size[2] = std::max(size[2], preset.min_plane_grid_m);
    }
  }
  mjr_makeContext(copy.get(), context, font_scale);
}

void DrawOverlayPanels(const Overlay& overlay, const mjrRect& viewport, double top_px_per_m,
                       const mjrContext& context) {
  if (!overlay.show_text) return;
  if (!overlay.text_lines.empty()) {
    std::string text;
    for (const std::string& line : overlay.text_lines) {
      if (!text.empty()) text += '\n';
      text += line;
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &context);
  }
  const auto text_width = [&context](const std::string& text) {
    int w = 0;
    for (const char ch : text) {
      const int c = static_cast<unsigned char>(ch);
      if (c < 127) w += context.charWidth[c];
    }
    return w;
  };
  const int pad = 4;
  const int row = context.charHeight + 2 * pad;
  // Legend, top right: a swatch of each colour and its meaning in white on a dark backing, one
  // entry a line (mjr_label centres its text: each label's box is as wide as its text).
  int width = 0;
  for (const LegendEntry& e : overlay.legend) width = std::max(width, text_width(e.label));
  const int swatch = context.charHeight;
  const int line = context.charHeight + pad;
  const int n = static_cast<int>(overlay.legend.size());
  const int backing_w = swatch + width + 4 * pad;
  const int left = viewport.width - backing_w;
  const int top = viewport.height;
  if (n > 0) {
    const mjrRect backing{left, top - n * line - 2 * pad, backing_w, n * line + 2 * pad};
    mjr_rectangle(backing, 0.0f, 0.0f, 0.0f, 0.5f);
  }
  for (int i = 0; i < n; ++i) {
    const LegendEntry& e = overlay.legend[static_cast<std::size_t>(i)];
    const int bottom = top - pad - (i + 1) * line;
    const mjrRect box{left + pad, bottom + pad / 2, swatch, swatch - pad};
    mjr_rectangle(box, e.rgba[0], e.rgba[1], e.rgba[2], 1.0f);
    const mjrRect text{left + 2 * pad + swatch, bottom, text_width(e.label) + pad, line};
    mjr_label(text, mjFONT_NORMAL, e.label.c_str(), 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f,
              &context);
  }
  // Scale bar (top camera): a black bar with white ends on a light backing, bottom right.
  const double px_per_m = top_px_per_m;
  if (overlay.scale_bar_m > 0 && px_per_m > 0) {
    const int bar = static_cast<int>(std::lround(overlay.scale_bar_m * px_per_m));
    const std::string label = FormatQuantity(overlay.scale_bar_m, "m");
    const int box_w = std::max(bar, text_width(label)) + 4 * pad;
    const mjrRect box{viewport.width - box_w - pad, pad, box_w, row + 4 * pad};
    mjr_rectangle(box, 1.0f, 1.0f, 1.0f, 0.8f);
    const mjrRect bar_rect{box.left + (box_w - bar) / 2, box.bottom + pad, bar, pad + 2};
    mjr_rectangle(bar_rect, 0.0f, 0.0f, 0.0f, 1.0f);
    const mjrRect left_tick{bar_rect.left, bar_rect.bottom, 2, 3 * pad};
    const mjrRect right_tick{bar_rect.left + bar - 2, bar_rect.bottom, 2, 3 * pad};
    mjr_rectangle(left_tick, 0.0f, 0.0f, 0.0f, 1.0f);
    mjr_rectangle(right_tick, 0.0f, 0.0f, 0.0f, 1.0f);
    const mjrRect text_rect{box.left, bar_rect.bottom + 3 * pad, box_w, row};
    mjr_label(text_rect, mjFONT_NORMAL, label.c_str(), 1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f,
              &context);
  }
}

}  // namespace clever::render
