#pragma once
/// An OSMesa (software OpenGL) context with its own RGBA colour buffer: no display, no GPU.
#include <cstdint>
#include <vector>

struct osmesa_context;  // OSMesaContext is `struct osmesa_context*`.

namespace clever::render {

/// Owns one OSMesa context and the RGBA buffer it draws into, and makes it current on construction.
/// MuJoCo's renderer draws into its own off-screen framebuffer object inside this context, so the
/// buffer here only needs to exist; its size is the size asked for. Not copyable, not movable.
class OffscreenContext {
 public:
  /// Throws clever::InputError when a size is outside [1, kMaxSize], std::runtime_error when OSMesa
  /// fails.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread (needed when several contexts exist).
  void MakeCurrent();

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

  static constexpr int kMaxSize = 8192;

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_rgba_;
  osmesa_context* context_ = nullptr;
};

}  // namespace clever::render
