#include "clever/render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "clever/core/error.h"

namespace clever::render {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw InputError("OffscreenContext: size " + std::to_string(width) + "x" +
                     std::to_string(height) + " is outside 1.." + std::to_string(kMaxSize) +
                     " in each direction");
  }
  buffer_rgba_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextExt(OSMESA_RGBA, depth 24, stencil 8, accum 8) failed");
  }
  MakeCurrent();
}

OffscreenContext::~OffscreenContext() { OSMesaDestroyContext(context_); }

void OffscreenContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, buffer_rgba_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " RGBA buffer");
  }
}

}  // namespace clever::render
