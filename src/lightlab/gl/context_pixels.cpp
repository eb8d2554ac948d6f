// Rasterization and per-fragment state (GL 2.1 tables 6.13–6.21): culling, the front face,
// depth test and range, write masks, viewport and scissor, point and line size, clear values and
// glClear; the pixel store alignments and glReadPixels.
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

int formatComponents(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_LUMINANCE:
    case GL_ALPHA:
    case GL_RED:
      return 1;
    default:
      return 0;
  }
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
}

void Context::pixelStore(GLenum pname, GLint value) {
  if (refuses()) return;
  switch (pname) {
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
      if (reject(value != 1 && value != 2 && value != 4 && value != 8, GL_INVALID_VALUE)) return;
      (pname == GL_PACK_ALIGNMENT ? client_.packAlignment : client_.unpackAlignment) = value;
      return;
    case GL_PACK_ROW_LENGTH:
    case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_ROW_LENGTH:
    case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS:
      if (value < 0) error(GL_INVALID_VALUE);
      // Accepted, not implemented: the pixel paths assume the default 0 (docs/gl.md).
      return;
    case GL_PACK_SWAP_BYTES:
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_SWAP_BYTES:
    case GL_UNPACK_LSB_FIRST:
      return;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

void Context::readPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                         GLenum type, void* pixels) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  const bool depth = format == GL_DEPTH_COMPONENT;
  if (reject(type != GL_UNSIGNED_BYTE && type != GL_FLOAT && !(depth && type == GL_UNSIGNED_INT),
             GL_INVALID_ENUM))
    return;
  const int n = depth ? 1 : formatComponents(format);
  if (n < 3 || format == GL_LUMINANCE_ALPHA) {
    if (!depth) {
      // Mesa reports an unsupported format with a valid type as GL_INVALID_OPERATION.
      error(GL_INVALID_OPERATION);
      return;
    }
  }
  if (depth && depthBits_ == 0) {
    error(GL_INVALID_OPERATION);  // GL 2.1 §4.3.2: no depth buffer
    return;
  }
  raster::Framebuffer* fb = framebuffer();
  if (!fb || pixels == nullptr) return;
  const int componentSize = type == GL_UNSIGNED_BYTE ? 1 : 4;
  const std::size_t stride = rowStride(width, n * componentSize, client_.packAlignment);
  auto* dst = static_cast<unsigned char*>(pixels);
  const double depthMax = std::ldexp(1.0, depthBits_) - 1.0;
  // Rows go out bottom first (GL 2.1 §4.3.2); pixels outside the framebuffer are left as they are
  // (their values are undefined in GL), and not visited: the loops run over the rectangle's part
  // inside the framebuffer only, whatever its size.
  auto inside = [](GLint origin, GLsizei size, int limit) {
    const std::int64_t from = std::max<std::int64_t>(0, -std::int64_t{origin});
    const std::int64_t to = std::min<std::int64_t>(size, std::int64_t{limit} - origin);
    return std::pair{static_cast<GLsizei>(from), static_cast<GLsizei>(std::max(from, to))};
  };
  const auto [j0, j1] = inside(y, height, fb->height);
  const auto [i0, i1] = inside(x, width, fb->width);
  for (GLsizei j = j0; j < j1; ++j) {
    const int fy = y + j;
    unsigned char* row = dst + static_cast<std::size_t>(j) * stride;
    for (GLsizei i = i0; i < i1; ++i) {
      const int fx = x + i;
      const std::size_t at = static_cast<std::size_t>(fy) * static_cast<std::size_t>(fb->width) +
                             static_cast<std::size_t>(fx);
      unsigned char* p =
          row + static_cast<std::size_t>(i) * static_cast<std::size_t>(n * componentSize);
      if (depth) {
        // Quantized to the depth buffer's bits, as Mesa's integer depth buffer stores it.
        const double d = std::round(static_cast<double>(fb->depth[at]) * depthMax);
        if (type == GL_FLOAT) {
          const auto v = static_cast<GLfloat>(d / depthMax);
          std::memcpy(p, &v, sizeof(v));
        } else if (type == GL_UNSIGNED_INT) {
          const auto v = static_cast<GLuint>(std::ldexp(d / depthMax, 32) >= 4294967295.0
                                                 ? 4294967295.0
                                                 : std::round(std::ldexp(d / depthMax, 32)));
          std::memcpy(p, &v, sizeof(v));
        } else {
          p[0] = static_cast<unsigned char>(std::lround(d / depthMax * 255.0));
        }
        continue;
      }
      const glm::u8vec4 c = fb->color[at];
      const bool bgr = format == GL_BGRA || format == GL_BGR;
      const unsigned char v[4] = {bgr ? c.b : c.r, c.g, bgr ? c.r : c.b, c.a};
      for (int k = 0; k < n; ++k) {
        if (type == GL_FLOAT) {
          const float f = static_cast<float>(v[k]) / 255.0f;
          std::memcpy(p + 4 * k, &f, sizeof(f));
        } else {
          p[k] = v[k];
        }
      }
    }
  }
}

}  // namespace lightlab::gl
