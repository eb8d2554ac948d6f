// Rasterization and per-fragment state (GL 2.1 tables 6.13–6.21): culling, the front face,
// depth test and range, write masks, viewport and scissor, point and line size, clear values and
// glClear (the pixel paths are context_raster.cpp's).
#include "lightlab/gl/context.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

namespace lightlab::gl {

namespace {

bool isDepthFunc(GLenum f) {
  return f >= GL_NEVER && f <= GL_ALWAYS;
}

}  // namespace

std::size_t rowStride(GLsizei width, int bytesPerPixel, GLint alignment) {
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(bytesPerPixel);
  const auto a = static_cast<std::size_t>(alignment);
  return (row + a - 1) / a * a;
}

void Context::frontFace(GLenum mode) {
  if (refuses(mode != GL_CW && mode != GL_CCW)) return;
  raster_.frontFace = mode;
}

void Context::cullFace(GLenum mode) {
  if (refuses(!isFace(mode))) return;
  raster_.cullFaceMode = mode;
}

void Context::depthFunc(GLenum func) {
  if (refuses(!isDepthFunc(func))) return;
  raster_.depthFunc = func;
}

void Context::depthMask(bool on) {
  if (refuses()) return;
  raster_.depthMask = on;
}

void Context::colorMask(bool r, bool g, bool b, bool a) {
  if (refuses()) return;
  raster_.colorMask = glm::bvec4(r, g, b, a);
}

void Context::depthRange(double zNear, double zFar) {
  if (refuses()) return;
  viewport_.depthNear = std::clamp(zNear, 0.0, 1.0);
  viewport_.depthFar = std::clamp(zFar, 0.0, 1.0);
}

void Context::viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  // GL 2.1 §2.11.1: width and height are clamped to GL_MAX_VIEWPORT_DIMS.
  viewport_.box = {x, y, std::min(width, kMaxViewport), std::min(height, kMaxViewport)};
  viewport_.set = true;
}

void Context::pointSize(float size) {
  if (refuses(!(size > 0.0f), GL_INVALID_VALUE)) return;
  raster_.pointSize = size;
}

void Context::lineWidth(float width) {
  if (refuses(!(width > 0.0f), GL_INVALID_VALUE)) return;
  raster_.lineWidth = width;
}

void Context::scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  raster_.scissor = {x, y, width, height};
}

void Context::clearColor(const glm::vec4& c) {
  if (refuses()) return;
  raster_.clearColor = clamp01(c);
}

void Context::clearDepth(double d) {
  if (refuses()) return;
  raster_.clearDepth = std::clamp(d, 0.0, 1.0);
}

void Context::clear(GLbitfield mask) {
  if (refuses()) return;
  constexpr GLbitfield kValid =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (reject((mask & ~kValid) != 0, GL_INVALID_VALUE)) return;
  // Selection and feedback write no pixels: Mesa clears only in GL_RENDER.
  if (!pipeline_ || select_.mode != GL_RENDER) return;
  drawShadowed();  // a clear starts the next frame: the recorded one is drawn first
  ++framebufferWrites_;
  // The clear honours the scissor box and the colour/depth masks (GL 2.1 §4.2.3).
  pipeline_->setState(pipelineState(false));
  if (mask & GL_COLOR_BUFFER_BIT) pipeline_->clearColor(raster_.clearColor);
  if ((mask & GL_DEPTH_BUFFER_BIT) && depthBits_ > 0) {
    pipeline_->clearDepth(static_cast<float>(raster_.clearDepth));
  }
  if (mask & GL_ACCUM_BUFFER_BIT) clearAccumBuffer();
  // The clear value's low 8 bits (GL 2.1 §4.2.3: masked to the buffer's bits).
  if ((mask & GL_STENCIL_BUFFER_BIT) && stencilBits_ > 0) {
    pipeline_->clearStencil(static_cast<std::uint8_t>(fragment_.clearStencil & 0xff));
  }
}

}  // namespace lightlab::gl
