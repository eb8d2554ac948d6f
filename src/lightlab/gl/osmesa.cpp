// The OSMesa context API (GL/osmesa.h) over lightlab::gl::Context. The pipeline's Framebuffer
// (RGBA8, bottom row first) is the source of truth for pixels; the caller's buffer receives a
// converted copy at the flush points — glFlush, glFinish, OSMesaGetColorBuffer, and making
// another context or buffer current when something was drawn since the last copy — as
// gallium's OSMesa copies its render target out at flushes. OSMesaDestroyContext writes nothing
// (programs free the buffer first, as Mesa's osdemo does). Nothing is read back from the buffer.
// Every call runs through noThrow() (entry.h): a failed allocation gives NULL or GL_FALSE.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>
#include <vector>

#include "lightlab/gl/entry.h"

struct osmesa_context {
  osmesa_context(GLenum f, int depthBits, std::shared_ptr<lightlab::gl::SharedObjects> shared)
      : gl(depthBits, std::move(shared)), format(f) {}

  lightlab::gl::Context gl;
  GLenum format;
  void* buffer = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  int width = 0;
  int height = 0;
  int rowLength = 0;               ///< OSMESA_ROW_LENGTH in pixels; 0: width
  bool yUp = true;                 ///< OSMESA_Y_UP: row 0 of the buffer is the bottom row
  std::vector<GLuint> depthCopy;   ///< OSMesaGetDepthBuffer's 24-bit values
  std::uint64_t copiedWrites = 0;  ///< Context::framebufferWrites() at the last copy
};

namespace {

thread_local osmesa_context* current = nullptr;

// The formats OSMesaCreateContext takes: the RGB ones, and OSMESA_COLOR_INDEX, which gallium's
// OSMesa creates but never makes current (no colour-index visual).
bool knownFormat(GLenum format) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
    case OSMESA_BGR:
    case OSMESA_RGB_565:
    case OSMESA_COLOR_INDEX:
      return true;
    default:
      return false;
  }
}

// The bytes per pixel of the caller's buffer for a format and OSMesaMakeCurrent's type, 0 for a
// pair gallium's OSMesa refuses (as measured with Mesa 22.3): RGBA, BGRA and ARGB take
// GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_FLOAT, RGB the same three, RGB_565 only
// GL_UNSIGNED_SHORT_5_6_5; BGR only GL_UNSIGNED_BYTE (Mesa refuses it with every type).
int bytesPerPixel(GLenum format, GLenum type) {
  const int components = format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
      if (type == GL_UNSIGNED_BYTE) return components;
      if (type == GL_UNSIGNED_SHORT) return components * 2;
      if (type == GL_FLOAT) return components * 4;
      return 0;
    case OSMESA_BGR:
      return type == GL_UNSIGNED_BYTE ? 3 : 0;
    case OSMESA_RGB_565:
      return type == GL_UNSIGNED_SHORT_5_6_5 ? 2 : 0;
    default:
      return 0;
  }
}

// A pixel of 16-bit or float channels, R, G, B (A) in that order whatever the format — gallium's
// OSMesa gives RGBA, BGRA and ARGB with GL_UNSIGNED_SHORT or GL_FLOAT the one R16G16B16A16 or
// R32G32B32A32 layout. The framebuffer's 8-bit levels widened exactly: k·257, k/255.
void storeWide(unsigned char* dst, const glm::u8vec4& p, int components, GLenum type) {
  for (int k = 0; k < components; ++k) {
    if (type == GL_UNSIGNED_SHORT) {
      const auto v = static_cast<std::uint16_t>(p[k] * 257u);
      std::memcpy(dst + k * 2, &v, sizeof(v));
    } else {
      const float v = static_cast<float>(p[k]) / 255.0f;
      std::memcpy(dst + k * 4, &v, sizeof(v));
    }
  }
}

// 8 bits to n bits, rounding to nearest (c·(2^n − 1)/255).
unsigned narrow(unsigned c, unsigned bits) {
  const unsigned maxValue = (1u << bits) - 1u;
  return (c * maxValue + 127u) / 255u;
}

/// Converts the framebuffer into the caller's buffer in the context's format and row order.
void copyOut(osmesa_context& c) {
  if (c.buffer == nullptr) return;
  const lightlab::raster::Framebuffer* fb = c.gl.framebuffer();
  if (!fb) return;
  c.copiedWrites = c.gl.framebufferWrites();
  const int bpp = bytesPerPixel(c.format, c.type);
  const bool wide = c.type == GL_UNSIGNED_SHORT || c.type == GL_FLOAT;
  const std::size_t rowBytes = static_cast<std::size_t>(c.rowLength > 0 ? c.rowLength : c.width) *
                               static_cast<std::size_t>(bpp);
  auto* out = static_cast<unsigned char*>(c.buffer);
  for (int y = 0; y < fb->height; ++y) {
    const int row = c.yUp ? y : fb->height - 1 - y;
    unsigned char* dst = out + static_cast<std::size_t>(row) * rowBytes;
    const glm::u8vec4* src =
        fb->color.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(fb->width);
    for (int x = 0; x < fb->width; ++x, dst += bpp) {
      const glm::u8vec4 p = src[x];
      if (wide) {
        storeWide(dst, p, c.format == OSMESA_RGB ? 3 : 4, c.type);
        continue;
      }
      switch (c.format) {
        case OSMESA_RGBA:
          dst[0] = p.r, dst[1] = p.g, dst[2] = p.b, dst[3] = p.a;
          break;
        case OSMESA_BGRA:
          dst[0] = p.b, dst[1] = p.g, dst[2] = p.r, dst[3] = p.a;
          break;
        case OSMESA_ARGB:
          dst[0] = p.a, dst[1] = p.r, dst[2] = p.g, dst[3] = p.b;
          break;
        case OSMESA_RGB:
          dst[0] = p.r, dst[1] = p.g, dst[2] = p.b;
          break;
        case OSMESA_BGR:
          dst[0] = p.b, dst[1] = p.g, dst[2] = p.r;
          break;
        case OSMESA_RGB_565: {
          // GL_UNSIGNED_SHORT_5_6_5: red in the top 5 bits, blue in the low 5 (native order).
          const auto v = static_cast<std::uint16_t>((narrow(p.r, 5) << 11) | (narrow(p.g, 6) << 5) |
                                                    narrow(p.b, 5));
          std::memcpy(dst, &v, sizeof(v));
          break;
        }
        default:
          break;
      }
    }
  }
}

/// Copies out only when something was drawn or cleared since the last copy.
void copyOutIfStale(osmesa_context& c) {
  if (c.gl.framebufferWrites() != c.copiedWrites) copyOut(c);
}

int threadsFromEnvironment() {
  // LP_NUM_THREADS, as llvmpipe reads it, so that both renderers run with the same threads.
  const char* s = std::getenv("LP_NUM_THREADS");
  if (s == nullptr || *s == '\0') return 0;
  const long n = std::strtol(s, nullptr, 10);
  return n > 0 && n <= 256 ? static_cast<int>(n) : 0;
}

void noOperation() {}

int roundDepthBits(GLint bits) {
  if (bits <= 0) return 0;
  return bits <= 16 ? 16 : bits <= 24 ? 24 : 32;
}

}  // namespace

namespace lightlab::gl {

Context* currentContext() {
  return current ? &current->gl : nullptr;
}

}  // namespace lightlab::gl

extern "C" {

OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                GLint accumBits, OSMesaContext sharelist) {
  return lightlab::gl::noThrow(OSMesaContext{nullptr}, [&]() -> OSMesaContext {
    if (!knownFormat(format)) return nullptr;
    auto shared = sharelist ? sharelist->gl.sharedObjects() : nullptr;
    auto* c = new osmesa_context(format, roundDepthBits(depthBits), std::move(shared));
    c->gl.setThreads(threadsFromEnvironment());
    c->gl.setAccumBits(accumBits);
    // Gallium's OSMesa: any stencil bits ask for an 8-bit stencil buffer (S8 or Z24_S8).
    c->gl.setStencilBits(stencilBits > 0 ? 8 : 0);
    return c;
  });
}

OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return lightlab::gl::noThrow(OSMesaContext{nullptr}, [&]() -> OSMesaContext {
    // Gallium's OSMesa: a 24-bit depth buffer and 8 stencil bits by default.
    return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
  });
}

OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList,
                                                    OSMesaContext sharelist) {
  return lightlab::gl::noThrow(OSMesaContext{nullptr}, [&]() -> OSMesaContext {
    GLenum format = OSMESA_RGBA;
    GLint depthBits = 24, stencilBits = 8, accumBits = 0;
    for (int i = 0; attribList && attribList[i] != 0; i += 2) {
      const int value = attribList[i + 1];
      switch (attribList[i]) {
        case OSMESA_FORMAT:
          format = static_cast<GLenum>(value);
          break;
        case OSMESA_DEPTH_BITS:
          depthBits = value;
          break;
        case OSMESA_STENCIL_BITS:
          stencilBits = value;
          break;
        case OSMESA_ACCUM_BITS:
          accumBits = value;
          break;
        case OSMESA_PROFILE:
          if (value != OSMESA_COMPAT_PROFILE) return nullptr;  // fixed function needs compat
          break;
        case OSMESA_CONTEXT_MAJOR_VERSION:
          if (value > 2) return nullptr;
          break;
        case OSMESA_CONTEXT_MINOR_VERSION:
          break;
        default:
          return nullptr;
      }
    }
    return OSMesaCreateContextExt(format, depthBits, stencilBits, accumBits, sharelist);
  });
}

void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  lightlab::gl::noThrow([&] {
    if (!ctx) return;
    if (current == ctx) current = nullptr;
    delete ctx;
  });
}

GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                       GLsizei height) {
  return lightlab::gl::noThrow(GLboolean{GL_FALSE}, [&]() -> GLboolean {
    if (!ctx && !buffer) {
      // Releases the current context (gallium's OSMesa accepts this).
      if (current) copyOutIfStale(*current);
      current = nullptr;
      return GL_TRUE;
    }
    if (!ctx || !buffer || width < 1 || height < 1 || width > lightlab::gl::kMaxViewport ||
        height > lightlab::gl::kMaxViewport) {
      return GL_FALSE;
    }
    // An unsupported format/type pair (and every type for OSMESA_COLOR_INDEX): refused.
    if (bytesPerPixel(ctx->format, type) == 0) return GL_FALSE;
    // Whatever was drawn for the previous binding and not yet flushed reaches its buffer first.
    if (current) copyOutIfStale(*current);
    // The surface first: if it cannot be allocated, the context keeps its old buffer (and draws
    // nothing until a binding succeeds).
    ctx->gl.bindSurface(width, height);
    ctx->buffer = buffer;
    ctx->type = type;
    ctx->width = width;
    ctx->height = height;
    osmesa_context* self = ctx;
    ctx->gl.onFlush = [self] { copyOut(*self); };
    current = ctx;
    return GL_TRUE;
  });
}

OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
  return lightlab::gl::noThrow(OSMesaContext{nullptr}, [&]() -> OSMesaContext { return current; });
}

void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  lightlab::gl::noThrow([&] {
    if (!current) return;
    switch (pname) {
      // Mesa records no GL error for a negative length or an unknown pname (it has no context
      // to record one in) and keeps the negative length; copies then use the width.
      case OSMESA_ROW_LENGTH:
        current->rowLength = value;
        return;
      case OSMESA_Y_UP:
        current->yUp = value != 0;
        return;
      default:
        return;
    }
  });
}

void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  lightlab::gl::noThrow([&] {
    if (!value) return;
    switch (pname) {
      case OSMESA_WIDTH:
        *value = current ? current->width : 0;
        return;
      case OSMESA_HEIGHT:
        *value = current ? current->height : 0;
        return;
      case OSMESA_FORMAT:
        *value = current ? static_cast<GLint>(current->format) : 0;
        return;
      case OSMESA_TYPE:
        *value = current ? static_cast<GLint>(current->type) : 0;
        return;
      case OSMESA_ROW_LENGTH:
        *value = current ? current->rowLength : 0;
        return;
      case OSMESA_Y_UP:
        *value = current ? (current->yUp ? 1 : 0) : 0;
        return;
      case OSMESA_MAX_WIDTH:
      case OSMESA_MAX_HEIGHT:
        *value = lightlab::gl::kMaxViewport;
        return;
      default:  // as Mesa: the value untouched, no GL error
        return;
    }
  });
}

GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height,
                                          GLint* bytesPerValue, void** buffer) {
  return lightlab::gl::noThrow(GLboolean{GL_FALSE}, [&]() -> GLboolean {
    lightlab::raster::Framebuffer* fb = c ? c->gl.framebuffer() : nullptr;
    if (!fb || c->gl.depthBits() == 0) {
      if (width) *width = 0;
      if (height) *height = 0;
      if (bytesPerValue) *bytesPerValue = 0;
      if (buffer) *buffer = nullptr;
      return GL_FALSE;
    }
    // A copy, refreshed per call: 24-bit unsigned depth in 32-bit words, bottom row first.
    c->depthCopy.resize(fb->depth.size());
    for (std::size_t i = 0; i < fb->depth.size(); ++i) {
      c->depthCopy[i] =
          static_cast<GLuint>(std::lround(static_cast<double>(fb->depth[i]) * 16777215.0));
    }
    if (width) *width = fb->width;
    if (height) *height = fb->height;
    if (bytesPerValue) *bytesPerValue = 4;
    if (buffer) *buffer = c->depthCopy.data();
    return GL_TRUE;
  });
}

GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height,
                                          GLint* format, void** buffer) {
  return lightlab::gl::noThrow(GLboolean{GL_FALSE}, [&]() -> GLboolean {
    if (!c || !c->buffer) {
      if (width) *width = 0;
      if (height) *height = 0;
      if (format) *format = 0;
      if (buffer) *buffer = nullptr;
      return GL_FALSE;
    }
    copyOut(*c);
    if (width) *width = c->width;
    if (height) *height = c->height;
    if (format) *format = static_cast<GLint>(c->format);
    if (buffer) *buffer = c->buffer;
    return GL_TRUE;
  });
}

OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  return lightlab::gl::noThrow(OSMESAproc{nullptr}, [&]() -> OSMESAproc {
    if (!funcName) return nullptr;
    const std::string_view name(funcName);
    if (name == "OSMesaCreateContext") return reinterpret_cast<OSMESAproc>(&OSMesaCreateContext);
    if (name == "OSMesaCreateContextExt")
      return reinterpret_cast<OSMESAproc>(&OSMesaCreateContextExt);
    if (name == "OSMesaCreateContextAttribs") {
      return reinterpret_cast<OSMESAproc>(&OSMesaCreateContextAttribs);
    }
    if (name == "OSMesaDestroyContext") return reinterpret_cast<OSMESAproc>(&OSMesaDestroyContext);
    if (name == "OSMesaMakeCurrent") return reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent);
    if (name == "OSMesaGetCurrentContext") {
      return reinterpret_cast<OSMESAproc>(&OSMesaGetCurrentContext);
    }
    if (name == "OSMesaPixelStore") return reinterpret_cast<OSMESAproc>(&OSMesaPixelStore);
    if (name == "OSMesaGetIntegerv") return reinterpret_cast<OSMESAproc>(&OSMesaGetIntegerv);
    if (name == "OSMesaGetDepthBuffer") return reinterpret_cast<OSMESAproc>(&OSMesaGetDepthBuffer);
    if (name == "OSMesaGetColorBuffer") return reinterpret_cast<OSMESAproc>(&OSMesaGetColorBuffer);
    if (name == "OSMesaGetProcAddress") return reinterpret_cast<OSMESAproc>(&OSMesaGetProcAddress);
    if (name == "OSMesaColorClamp") return reinterpret_cast<OSMESAproc>(&OSMesaColorClamp);
    if (OSMESAproc p = lightlab::gl::glProcAddress(funcName)) return p;
    // Mesa's dispatch hands out a stub for any gl-prefixed name, implemented or not; so do we (a
    // function that does nothing).
    return name.starts_with("gl") ? &noOperation : nullptr;
  });
}

void GLAPIENTRY OSMesaColorClamp(GLboolean enable) {
  lightlab::gl::noThrow([&] {
    // Colours are always clamped to [0, 1] here, as with the default OSMesaColorClamp(GL_TRUE).
    (void)enable;
  });
}

}  // extern "C"
