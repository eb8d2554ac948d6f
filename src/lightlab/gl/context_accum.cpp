// The accumulation buffer (GL 2.1 §4.2.4): glAccum, glClearAccum and glClear's
// GL_ACCUM_BUFFER_BIT, with Mesa's arithmetic (main/accum.c over OSMesa's
// PIPE_FORMAT_R16G16B16A16_SNORM buffer): 16-bit signed values for [−1, 1] (32767 is 1), float
// products truncated to integers, sums that wrap around as Mesa's GLshort arithmetic does, and
// GL_RETURN's conversion to 8 bits as util_format's: ⌊255·clamp(c) + 0.5⌋. Every operation
// covers the scissor box (the whole surface without the scissor test).
#include <algorithm>
#include <cstdint>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {

// C's (GLshort) of a float on x86-64, as gcc compiles Mesa: cvttss2si to 32 bits (out of range
// or NaN: INT_MIN), then the low 16 bits.
std::int16_t toShort(float f) {
  const std::int32_t i =
      f > -2147483648.0f && f < 2147483648.0f ? static_cast<std::int32_t>(f) : INT32_MIN;
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<std::uint32_t>(i)));
}

// a + b stored into a GLshort (modulo 2^16).
std::int16_t wrapAdd(std::int16_t a, std::int16_t b) {
  return static_cast<std::int16_t>(
      static_cast<std::uint16_t>(static_cast<std::uint16_t>(a) + static_cast<std::uint16_t>(b)));
}

// Mesa's FLOAT_TO_SHORT: ((GLint)(65535·x) − 1) / 2, C's truncating division.
std::int16_t floatToShort(float x) {
  return static_cast<std::int16_t>((static_cast<std::int32_t>(65535.0f * x) - 1) / 2);
}

// The scissor box (the whole surface without the scissor test) ∩ the surface, as
// [x0, x1) × [y0, y1).
struct Box {
  int x0, y0, x1, y1;
};
Box box(const raster::Framebuffer& fb, bool scissorTest, const raster::PixelRect& scissor) {
  if (!scissorTest) return {0, 0, fb.width, fb.height};
  auto clamp = [](std::int64_t v, int limit) { return int(std::clamp<std::int64_t>(v, 0, limit)); };
  return {clamp(scissor.x, fb.width), clamp(scissor.y, fb.height),
          clamp(std::int64_t{scissor.x} + scissor.width, fb.width),
          clamp(std::int64_t{scissor.y} + scissor.height, fb.height)};
}

}  // namespace

void Context::setAccumBits(int accumBits) {
  pixels_.accum.bits = accumBits > 0 ? 16 : 0;  // OSMesa's one accum format
}

AccumBuffer& Context::accumBuffer() {
  AccumBuffer& a = pixels_.accum;
  if (framebuffer_ && (a.width != framebuffer_->width || a.height != framebuffer_->height)) {
    a.width = framebuffer_->width;
    a.height = framebuffer_->height;
    a.values.assign(std::size_t(a.width) * std::size_t(a.height), glm::i16vec4(0));
  }
  return a;
}

void Context::clearAccum(const glm::vec4& c) {
  if (refuses()) return;
  pixels_.accum.clear = glm::clamp(c, glm::vec4(-1.0f), glm::vec4(1.0f));
}

void Context::clearAccumBuffer() {
  if (pixels_.accum.bits == 0 || !framebuffer_) return;  // no accum buffer: not an error
  AccumBuffer& a = accumBuffer();
  const glm::i16vec4 v(floatToShort(a.clear.r), floatToShort(a.clear.g), floatToShort(a.clear.b),
                       floatToShort(a.clear.a));
  const Box r = box(*framebuffer_, raster_.scissorTest, raster_.scissor);
  for (int y = r.y0; y < r.y1; ++y) {
    std::fill_n(a.values.begin() + std::ptrdiff_t(y) * a.width + r.x0, std::max(0, r.x1 - r.x0), v);
  }
}

void Context::accum(GLenum op, float value) {
  if (refuses(op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD))
    return;
  if (reject(pixels_.accum.bits == 0, GL_INVALID_OPERATION)) return;
  raster::Framebuffer* fb = framebuffer();  // everything drawn first
  if (!fb) return;
  AccumBuffer& a = accumBuffer();
  const Box r = box(*fb, raster_.scissorTest, raster_.scissor);
  auto each = [&](auto&& f) {
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t at = std::size_t(y) * std::size_t(a.width) + std::size_t(x);
        f(a.values[at], fb->color[at]);
      }
    }
  };
  switch (op) {
    case GL_ADD:
      if (value != 0.0f) {
        const std::int16_t incr = toShort(value * 32767.0f);
        each([&](glm::i16vec4& acc, glm::u8vec4&) {
          for (int k = 0; k < 4; ++k) acc[k] = wrapAdd(acc[k], incr);
        });
      }
      break;
    case GL_MULT:
      if (value != 1.0f) {
        each([&](glm::i16vec4& acc, glm::u8vec4&) {
          for (int k = 0; k < 4; ++k) acc[k] = toShort(float(acc[k]) * value);
        });
      }
      break;
    case GL_ACCUM:
    case GL_LOAD:
      if (op == GL_LOAD || value != 0.0f) {
        const float scale = value * 32767.0f;
        const bool load = op == GL_LOAD;
        each([&](glm::i16vec4& acc, glm::u8vec4& c) {
          for (int k = 0; k < 4; ++k) {
            // The colour unpacked as util_format does: c · (1/255) in float.
            const std::int16_t v = toShort(float(c[k]) * (1.0f / 255.0f) * scale);
            acc[k] = load ? v : wrapAdd(acc[k], v);
          }
        });
      }
      break;
    default: {  // GL_RETURN, under the colour mask
      ++framebufferWrites_;
      const float scale = value / 32767.0f;
      const glm::bvec4 mask = raster_.colorMask;
      each([&](glm::i16vec4& acc, glm::u8vec4& c) {
        for (int k = 0; k < 4; ++k) {
          if (!mask[k]) continue;
          const float f = float(acc[k]) * scale;
          const float v = f > 0.0f ? std::min(f, 1.0f) : 0.0f;  // (NaN: 0, as x86 converts)
          c[k] = static_cast<std::uint8_t>(static_cast<int>(v * 255.0f + 0.5f));
        }
      });
      break;
    }
  }
}

}  // namespace lightlab::gl
