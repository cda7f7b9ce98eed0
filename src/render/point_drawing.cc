#include "clever/render/point_drawing.h"

#define GL_GLEXT_PROTOTYPES 1  // glBindBuffer (OpenGL 1.5), which OSMesa exports
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace clever::render {

Eigen::Matrix4d SceneProjection(const mjvScene& scene, const mjrRect& viewport) {
  const mjvGLCamera cam = mjv_averageCamera(scene.camera, scene.camera + 1);
  // As mjr_render: the frustum's half width follows the viewport's aspect.
  const double top = cam.frustum_top, bottom = cam.frustum_bottom;
  const double half_width = 0.5 * static_cast<double>(viewport.width) /
                            static_cast<double>(viewport.height) * (top - bottom);
  const double l = cam.frustum_center - half_width, r = cam.frustum_center + half_width;
  const double n = cam.frustum_near, f = cam.frustum_far;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();  // glFrustum(l, r, bottom, top, n, f)
  P(0, 0) = 2 * n / (r - l);
  P(0, 2) = (r + l) / (r - l);
  P(1, 1) = 2 * n / (top - bottom);
  P(1, 2) = (top + bottom) / (top - bottom);
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = -1;
  return P;
}

Eigen::Matrix4d SceneView(const mjvScene& scene) {
  const mjvGLCamera cam = mjv_averageCamera(scene.camera, scene.camera + 1);
  const Eigen::Vector3d eye(cam.pos[0], cam.pos[1], cam.pos[2]);
  const Eigen::Vector3d forward =
      Eigen::Vector3d(cam.forward[0], cam.forward[1], cam.forward[2]).normalized();
  const Eigen::Vector3d up(cam.up[0], cam.up[1], cam.up[2]);
  const Eigen::Vector3d s = forward.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(forward).normalized();
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -forward.transpose();
  V(0, 3) = -s.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = forward.dot(eye);
  return V;
}

void DrawOverlayPoints(const Overlay& overlay, const mjvScene& scene, const mjrRect& viewport) {
  if (!overlay.show_points || overlay.point_sets.empty()) return;
  const mjvGLCamera cam = mjv_averageCamera(scene.camera, scene.camera + 1);
  const Eigen::Vector3f eye(cam.pos[0], cam.pos[1], cam.pos[2]);
  const Eigen::Matrix4d P = SceneProjection(scene, viewport);
  const Eigen::Matrix4d V = SceneView(scene);

  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadMatrixd(P.data());  // Eigen's default storage is column-major, as OpenGL's
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadMatrixd(V.data());
  glViewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_FOG);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_POINT_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  const auto lift = static_cast<float>(kPointLift_m);
  // One vertex array a set, lifted towards this frame's eye: a single draw call, not a call a
  // point.
  std::vector<Eigen::Vector3f> lifted;
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_VERTEX_ARRAY);
  // Client memory, not a buffer object MuJoCo may have left bound (its skins use them).
  GLint bound_buffer = 0;
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &bound_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  for (const PointSet& set : overlay.point_sets) {
    if (!set.points_W || set.count == 0) continue;
    const std::size_t n = std::min(set.count, set.points_W->size());
    lifted.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f& p = (*set.points_W)[i];
      const Eigen::Vector3f to_eye = eye - p;
      const float d = to_eye.norm();
      lifted[i] = d > lift ? Eigen::Vector3f(p + lift / d * to_eye) : p;
    }
    if (set.on_top) {
      glDisable(GL_DEPTH_TEST);
    } else {
      glEnable(GL_DEPTH_TEST);
    }
    glPointSize(set.size_px);
    glColor4f(set.rgba[0], set.rgba[1], set.rgba[2], 1.0f);
    glVertexPointer(3, GL_FLOAT, static_cast<GLsizei>(sizeof(Eigen::Vector3f)), lifted.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  }
  glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(bound_buffer));
  glPopClientAttrib();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopAttrib();
}

}  // namespace clever::render
