// A current OSMesa (Mesa llvmpipe) context for differential tests: the reference OpenGL.
// Creating it makes it current on the calling thread; destroying it releases it.
#pragma once

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace lightlab::testing {

class OsMesaContext {
 public:
  OsMesaContext(int width, int height) : width_(width), height_(height) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (ctx_ == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
    pixels_.resize(std::size_t(width) * std::size_t(height) * 4);
    if (!OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(ctx_);
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
  ~OsMesaContext() { OSMesaDestroyContext(ctx_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// RGBA8, bottom-up rows (OSMesa's default).
  const std::vector<unsigned char>& pixels() const { return pixels_; }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<unsigned char> pixels_;
};

}  // namespace lightlab::testing
