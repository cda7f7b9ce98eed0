#include "clever/view/live_window.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <cstring>

#include "clever/render/scene_drawing.h"

namespace clever::view {
namespace {

/// GLFW reports errors through one process-wide callback: the last description is kept for the
/// NoDisplayError message.
std::string& LastGlfwError() {
  static std::string last;
  return last;
}

void OnGlfwError(int code, const char* description) {
  LastGlfwError() = std::string(description != nullptr ? description : "unknown error") +
                    " (GLFW error " + std::to_string(code) + ")";
}

std::vector<InputEvent>* EventsOf(GLFWwindow* w) {
  return static_cast<std::vector<InputEvent>*>(glfwGetWindowUserPointer(w));
}

void OnKey(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  EventsOf(w)->push_back({InputEvent::Kind::kKey, key, action, mods, 0.0, 0.0});
}

void OnButton(GLFWwindow* w, int button, int action, int mods) {
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  EventsOf(w)->push_back({InputEvent::Kind::kButton, button, action, mods, x, y});
}

void OnCursor(GLFWwindow* w, double x, double y) {
  EventsOf(w)->push_back({InputEvent::Kind::kCursor, 0, 0, 0, x, y});
}

void OnScroll(GLFWwindow* w, double dx, double dy) {
  EventsOf(w)->push_back({InputEvent::Kind::kScroll, 0, 0, 0, dx, dy});
}

std::string CameraKey(const render::CameraMode& c) {
  return std::to_string(static_cast<int>(c.kind)) + ":" + c.name;
}

}  // namespace

std::string DisplayProblem() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 == nullptr || *x11 == '\0') && (wayland == nullptr || *wayland == '\0'))
    return "no display: neither DISPLAY nor WAYLAND_DISPLAY is set (run it in a desktop session, "
           "or under xvfb-run)";
  return "";
}

LiveWindow::LiveWindow(const mjModel* m, const WindowSettings& settings)
    : model_(m), settings_(settings), preset_(render::QualityPreset::For(settings.quality)) {
  glfwSetErrorCallback(OnGlfwError);
  if (glfwInit() != GLFW_TRUE) {
    const char* display = std::getenv("DISPLAY");
    throw NoDisplayError("cannot open the display" +
                         (display != nullptr ? " '" + std::string(display) + "'" : std::string()) +
                         ": " + LastGlfwError());
  }
  glfwWindowHint(GLFW_SAMPLES, preset_.multisamples);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ =
      glfwCreateWindow(settings.width, settings.height, settings.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string why = LastGlfwError();
    glfwTerminate();
    throw NoDisplayError("cannot make an OpenGL window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // the session paces itself to the wall clock
  glfwSetWindowUserPointer(window_, &events_);
  glfwSetKeyCallback(window_, OnKey);
  glfwSetMouseButtonCallback(window_, OnButton);
  glfwSetCursorPosCallback(window_, OnCursor);
  glfwSetScrollCallback(window_, OnScroll);
  glfwGetFramebufferSize(window_, &width_, &height_);

  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_defaultFreeCamera(m, &camera_);
  mjv_defaultFreeCamera(m, &free_camera_);
  const int font = width_ >= 1200 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  render::MakeRenderContext(m, preset_, width_, height_, font, &context_);
  mjr_setBuffer(mjFB_WINDOW, &context_);
  mjv_makeScene(m, &scene_, m->ngeom + m->nsite + m->njnt + 200 + settings.max_overlay_geoms);
  scene_.flags[mjRND_SHADOW] = preset_.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = preset_.reflections ? 1 : 0;
}

LiveWindow::~LiveWindow() {
  glfwMakeContextCurrent(window_);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<InputEvent> LiveWindow::PollEvents() {
  glfwPollEvents();
  std::vector<InputEvent> out;
  out.swap(events_);
  return out;
}

bool LiveWindow::CloseRequested() const { return glfwWindowShouldClose(window_) != 0; }

void LiveWindow::Render(const mjData* d, const render::Overlay& overlay,
                        const render::CameraMode& camera, bool free_camera,
                        const mjvPerturb& perturb) {
  glfwMakeContextCurrent(window_);
  glfwGetFramebufferSize(window_, &width_, &height_);
  if (CameraKey(camera) != camera_key_) {
    tracked_body_ = render::InitCamera(model_, camera, &camera_);
    camera_key_ = CameraKey(camera);
  }
  mjvCamera* cam = &free_camera_;
  if (!free_camera) {
    render::PlaceCamera(model_, d, camera, tracked_body_, &camera_);
    cam = &camera_;
  }
  // mjv_updateScene uses the data only as scratch space for its stack: the state is not changed.
  mjvPerturb shown = perturb;
  mjv_updateScene(model_, const_cast<mjData*>(d), &option_, &shown, cam, mjCAT_ALL, &scene_);
  if (!free_camera) render::ApplyTopFrustum(camera, &scene_);
  render::AddOverlayGeoms(overlay, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  render::DrawOverlayPanels(
      overlay, viewport, free_camera ? 0.0 : render::TopPixelsPerMetre(camera, height_), context_);
}

void LiveWindow::Draw(const mjData* d, const render::Overlay& overlay,
                      const render::CameraMode& camera, bool free_camera, const mjvPerturb& perturb,
                      const std::string& help, std::vector<std::uint8_t>* rgb_top_down) {
  Render(d, overlay, camera, free_camera, perturb);
  const mjrRect viewport{0, 0, width_, height_};
  if (!help.empty()) {
    // Two columns: what comes before each line's tab, and what after.
    std::string keys, what;
    std::size_t start = 0;
    while (start <= help.size()) {
      std::size_t end = help.find('\n', start);
      if (end == std::string::npos) end = help.size();
      const std::string line = help.substr(start, end - start);
      const std::size_t tab = line.find('\t');
      if (!keys.empty()) {
        keys += '\n';
        what += '\n';
      }
      keys += line.substr(0, tab);
      what += tab == std::string::npos ? "" : line.substr(tab + 1);
      start = end + 1;
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, keys.c_str(), what.c_str(), &context_);
  }
  if (rgb_top_down != nullptr) {
    const std::size_t row = static_cast<std::size_t>(width_) * 3;
    const std::size_t h = static_cast<std::size_t>(height_);
    rows_bottom_up_.resize(row * h);
    mjr_readPixels(rows_bottom_up_.data(), nullptr, viewport, &context_);
    rgb_top_down->resize(row * h);
    for (std::size_t y = 0; y < h; ++y) {
      std::memcpy(rgb_top_down->data() + y * row, rows_bottom_up_.data() + (h - 1 - y) * row, row);
    }
  }
  glfwSwapBuffers(window_);
}

void LiveWindow::DrawMessage(const std::string& text) {
  glfwMakeContextCurrent(window_);
  glfwGetFramebufferSize(window_, &width_, &height_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_rectangle(viewport, 0.1f, 0.1f, 0.12f, 1.0f);
  mjr_overlay(mjFONT_BIG, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &context_);
  glfwSwapBuffers(window_);
}

int LiveWindow::Select(const mjData* d, double x, double y, mjtNum point_W[3]) {
  int geom = -1;
  int skin = -1;
  const mjtNum aspect = static_cast<mjtNum>(width_) / std::max(height_, 1);
  // Window y grows downwards, MuJoCo's relative y upwards.
  return mjv_select(model_, d, &option_, aspect, x / width_, (height_ - y) / height_, &scene_,
                    point_W, &geom, &skin);
}

void LiveWindow::FreeCameraFrom(const mjData* d, const render::CameraMode& camera) {
  if (camera.kind == render::CameraMode::Kind::kNamed) {
    mjv_defaultFreeCamera(model_, &free_camera_);
    return;
  }
  if (CameraKey(camera) != camera_key_) {
    tracked_body_ = render::InitCamera(model_, camera, &camera_);
    camera_key_ = CameraKey(camera);
  }
  render::PlaceCamera(model_, d, camera, tracked_body_, &camera_);
  free_camera_ = camera_;
  free_camera_.type = mjCAMERA_FREE;
  if (camera.kind == render::CameraMode::Kind::kTop) free_camera_.distance = 6.0;
}

void LiveWindow::MoveFreeCamera(int action, double dx, double dy) {
  mjv_moveCamera(model_, action, dx / height_, dy / height_, &scene_, &free_camera_);
}

void LiveWindow::MovePerturb(const mjData* d, int action, double dx, double dy,
                             mjvPerturb* perturb) {
  mjv_movePerturb(model_, d, action, dx / height_, dy / height_, &scene_, perturb);
}

void LiveWindow::InitPerturb(mjData* d, mjvPerturb* perturb) {
  mjv_initPerturb(model_, d, &scene_, perturb);
}

}  // namespace clever::view
