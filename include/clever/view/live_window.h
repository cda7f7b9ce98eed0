#pragma once
/// A GLFW window (a real OpenGL context, GLX on X11) that draws a MuJoCo model's state with the
/// overlays and cameras of the videos (render/scene_drawing.h), collects the keyboard and mouse
/// input, and turns mouse drags into MuJoCo's selection, camera motion and perturbation.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "clever/render/overlay.h"
#include "clever/render/quality_preset.h"
#include "clever/render/scene_renderer.h"

struct GLFWwindow;

namespace clever::view {

/// Why no window can be opened here ("" when a display is named): neither DISPLAY nor
/// WAYLAND_DISPLAY is set.
std::string DisplayProblem();

/// The display could not be opened or the window not made (a message naming the reason).
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One input event, in the order they came (GLFW's key, action and modifier codes).
struct InputEvent {
  enum class Kind { kKey, kButton, kCursor, kScroll };
  Kind kind = Kind::kKey;
  int code = 0;    ///< kKey: GLFW_KEY_*; kButton: GLFW_MOUSE_BUTTON_*
  int action = 0;  ///< GLFW_PRESS, GLFW_RELEASE, GLFW_REPEAT
  int mods = 0;    ///< GLFW_MOD_* bits
  double x = 0.0;  ///< kCursor: window coordinates; kScroll: offsets
  double y = 0.0;
};

struct WindowSettings {
  int width = 1280;
  int height = 800;
  render::Quality quality = render::Quality::kDraft;
  std::string title = "clever view";
  int max_overlay_geoms = 4000;
};

/// Owns the GLFW window, MuJoCo's scene and context for it, the visual options and the free
/// camera. One per process (it initialises and terminates GLFW). The model must outlive it.
class LiveWindow {
 public:
  /// Throws NoDisplayError when GLFW cannot start (no display) or the window cannot be made.
  LiveWindow(const mjModel* m, const WindowSettings& settings);
  ~LiveWindow();
  LiveWindow(const LiveWindow&) = delete;
  LiveWindow& operator=(const LiveWindow&) = delete;

  /// Polls the window system; returns and clears the events since the last call.
  std::vector<InputEvent> PollEvents();
  /// Whether the window's close button was pressed.
  [[nodiscard]] bool CloseRequested() const;

  /// Draws the state in `d` from `camera` (Follow and Top placed on their body, Named fixed; a
  /// free camera when `free_camera`), the overlay and its panels, `help` bottom left in two columns
  /// (each line's text before and after its tab; none when empty), and the perturbation's
  /// selection; then swaps. When `rgb_top_down` is not null, the frame's pixels are read into it
  /// first (width()*height()*3 bytes, top row first).
  void Draw(const mjData* d, const render::Overlay& overlay, const render::CameraMode& camera,
            bool free_camera, const mjvPerturb& perturb, const std::string& help,
            std::vector<std::uint8_t>* rgb_top_down = nullptr);
  /// Draws only a text screen (e.g. after the run ended), then swaps.
  void DrawMessage(const std::string& text);

  /// The body under window point (x, y) (-1: none) and the point hit, in W.
  int Select(const mjData* d, double x, double y, mjtNum point_W[3]);
  /// Starts the free camera where `camera` is at the instant of `d`.
  void FreeCameraFrom(const mjData* d, const render::CameraMode& camera);
  /// Moves the free camera (mjv_moveCamera) by a cursor motion of (dx, dy) pixels.
  void MoveFreeCamera(int action, double dx, double dy);
  /// Moves the perturbation's reference (mjv_movePerturb) by a cursor motion of (dx, dy) pixels.
  void MovePerturb(const mjData* d, int action, double dx, double dy, mjvPerturb* perturb);
  /// Starts a perturbation of perturb->select at its current pose (mjv_initPerturb).
  void InitPerturb(mjData* d, mjvPerturb* perturb);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  void Render(const mjData* d, const render::Overlay& overlay, const render::CameraMode& camera,
              bool free_camera, const mjvPerturb& perturb);

  const mjModel* model_;
  WindowSettings settings_;
  render::QualityPreset preset_;
  GLFWwindow* window_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;       ///< the placed Follow/Top/Named camera
  mjvCamera free_camera_;  ///< moved by the mouse
  int tracked_body_ = -1;
  std::string camera_key_;  ///< which CameraMode camera_ was set up for
  std::vector<InputEvent> events_;
  std::vector<std::uint8_t> rows_bottom_up_;
};

}  // namespace clever::view
