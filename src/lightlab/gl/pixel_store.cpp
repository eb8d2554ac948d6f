// Client pixel rectangles (pixel_state.h): where each pixel lies under the pixel store modes
// (GL 2.1 §3.6.4), unpacking to floats (table 2.9, with GL 4.2's signed rule as Mesa converts
// through its SNORM textures) and packing floats back (§4.3.2).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "lightlab/gl/pixel_state.h"

namespace lightlab::gl {

int pixelComponents(GLenum format) {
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
    case GL_GREEN:
    case GL_BLUE:
    case GL_DEPTH_COMPONENT:
    case GL_STENCIL_INDEX:
    case GL_COLOR_INDEX:
      return 1;
    default:
      return 0;
  }
}

glm::vec4 pixelToRgba(GLenum format, const float* c) {
  switch (format) {
    case GL_RGBA:
      return {c[0], c[1], c[2], c[3]};
    case GL_BGRA:
      return {c[2], c[1], c[0], c[3]};
    case GL_RGB:
      return {c[0], c[1], c[2], 1.0f};
    case GL_BGR:
      return {c[2], c[1], c[0], 1.0f};
    case GL_LUMINANCE_ALPHA:
      return {c[0], c[0], c[0], c[1]};
    case GL_LUMINANCE:
      return {c[0], c[0], c[0], 1.0f};
    case GL_ALPHA:
      return {0.0f, 0.0f, 0.0f, c[0]};
    case GL_RED:
      return {c[0], 0.0f, 0.0f, 1.0f};
    case GL_GREEN:
      return {0.0f, c[0], 0.0f, 1.0f};
    case GL_BLUE:
      return {0.0f, 0.0f, c[0], 1.0f};
    default:  // GL_COLOR_INDEX: drawPixels maps it (PixelMaps::indexToRgba)
      return glm::vec4(0.0f);
  }
}

namespace {

// Table entry of an index: masked by the table's size less 1 (a power of two for the index
// tables; Mesa's `index & mask`).
float entry(const std::vector<float>& table, std::int64_t index) {
  return table[static_cast<std::size_t>(static_cast<std::uint64_t>(index) & (table.size() - 1))];
}

// A colour component through its table: clamped, times size − 1, rounded half to even
// (Mesa's _mesa_map_rgba, _mesa_lroundevenf).
float lookup(const std::vector<float>& table, float c) {
  const float scale = static_cast<float>(table.size() - 1);
  const float x = std::clamp(c, 0.0f, 1.0f) * scale;
  return table[static_cast<std::size_t>(std::nearbyint(x))];
}

}  // namespace

glm::vec4 PixelMaps::mapColor(const glm::vec4& c) const {
  return {lookup(tables[6], c.r), lookup(tables[7], c.g), lookup(tables[8], c.b),
          lookup(tables[9], c.a)};
}

glm::vec4 PixelMaps::indexToRgba(std::int64_t index) const {
  return {entry(tables[2], index), entry(tables[3], index), entry(tables[4], index),
          entry(tables[5], index)};
}

std::int64_t PixelMaps::mapStencil(std::int64_t index) const {
  return static_cast<std::int64_t>(entry(tables[1], index));
}

std::int64_t shiftedIndex(const PixelTransfer& t, std::int64_t index) {
  // Mesa's _mesa_shift_and_offset_ci, on GLuint indices.
  auto i = static_cast<std::uint32_t>(index);
  if (t.indexShift > 0) {
    i = t.indexShift >= 32 ? 0u : i << t.indexShift;
  } else if (t.indexShift < 0) {
    i = t.indexShift <= -32 ? 0u : i >> -t.indexShift;
  }
  return static_cast<std::uint32_t>(i + static_cast<std::uint32_t>(t.indexOffset));
}

int pixelTypeSize(GLenum type) {
  switch (type) {
    case GL_BITMAP:
      return 0;
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
    default:
      return -1;
  }
}

ImageLayout imageLayout(const PixelStoreModes& modes, GLsizei width, int n, int size) {
  const auto l = static_cast<std::size_t>(modes.rowLength > 0 ? modes.rowLength : width);
  const auto a = static_cast<std::size_t>(modes.alignment);
  ImageLayout layout;
  if (size == 0) {
    // GL_BITMAP: k = a·⌈l / 8a⌉ bytes a row; SKIP_PIXELS counts bits (GL 2.1 §3.6.4).
    layout.rowBytes = a * ((l + 8 * a - 1) / (8 * a));
    const auto skip = static_cast<std::size_t>(modes.skipPixels);
    layout.first = static_cast<std::size_t>(modes.skipRows) * layout.rowBytes + skip / 8;
    layout.bitOffset = static_cast<int>(skip % 8);
    return layout;
  }
  // k = n·l components a row when s ≥ a, else (a / s)·⌈s·n·l / a⌉: in bytes, s·n·l rounded up to
  // a multiple of a either way (s and a are powers of two).
  const std::size_t s = static_cast<std::size_t>(size);
  const std::size_t bytes = s * static_cast<std::size_t>(n) * l;
  layout.rowBytes = (bytes + a - 1) / a * a;
  layout.first = static_cast<std::size_t>(modes.skipRows) * layout.rowBytes +
                 static_cast<std::size_t>(modes.skipPixels) * static_cast<std::size_t>(n) * s;
  return layout;
}

namespace {

// One component of `type` at p, its bytes swapped first under GL_UNPACK_SWAP_BYTES.
template <class T>
T load(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <class T>
void store(unsigned char* p, T v, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  std::memcpy(p, b, sizeof(T));
}

// A component as a float: unsigned b-bit c → c/(2^b − 1) (GL 2.1 table 2.9); signed c →
// max(c/(2^(b−1) − 1), −1), GL 4.2's rule, which Mesa's SNORM textures apply to glDrawPixels.
// `normalized` false (stencil and colour indices): the integer itself.
float component(const unsigned char* p, GLenum type, bool swap, bool normalized) {
  auto norm = [&](double c, double max, bool isSigned) {
    if (!normalized) return static_cast<float>(c);
    const double v = c / max;
    return static_cast<float>(isSigned ? std::max(v, -1.0) : v);
  };
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return norm(p[0], 255.0, false);
    case GL_BYTE:
      return norm(static_cast<signed char>(p[0]), 127.0, true);
    case GL_UNSIGNED_SHORT:
      return norm(load<GLushort>(p, swap), 65535.0, false);
    case GL_SHORT:
      return norm(load<GLshort>(p, swap), 32767.0, true);
    case GL_UNSIGNED_INT:
      return norm(load<GLuint>(p, swap), 4294967295.0, false);
    case GL_INT:
      return norm(load<GLint>(p, swap), 2147483647.0, true);
    case GL_FLOAT:
      return load<GLfloat>(p, swap);
    default:
      return 0.0f;
  }
}

}  // namespace

std::vector<float> unpackImage(const PixelStoreModes& modes, GLsizei width, GLsizei height,
                               GLenum format, GLenum type, const void* pixels) {
  const int n = pixelComponents(format);
  const int size = pixelTypeSize(type);
  const auto w = static_cast<std::size_t>(std::max(width, 0));
  const auto h = static_cast<std::size_t>(std::max(height, 0));
  std::vector<float> out(w * h * static_cast<std::size_t>(n), 0.0f);
  if (pixels == nullptr || n == 0 || size < 0) return out;
  const ImageLayout layout = imageLayout(modes, width, n, size);
  const auto* base = static_cast<const unsigned char*>(pixels) + layout.first;
  const bool normalized = format != GL_STENCIL_INDEX && format != GL_COLOR_INDEX;
  float* dst = out.data();
  for (std::size_t j = 0; j < h; ++j) {
    const unsigned char* row = base + j * layout.rowBytes;
    if (size == 0) {
      for (std::size_t i = 0; i < w; ++i) {
        const std::size_t bit = static_cast<std::size_t>(layout.bitOffset) + i;
        const unsigned char byte = row[bit / 8];
        const int shift = modes.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
        *dst++ = static_cast<float>((byte >> shift) & 1);
      }
      continue;
    }
    for (std::size_t c = 0; c < w * static_cast<std::size_t>(n); ++c) {
      *dst++ =
          component(row + c * static_cast<std::size_t>(size), type, modes.swapBytes, normalized);
    }
  }
  return out;
}

void packImage(const PixelStoreModes& modes, GLsizei width, GLsizei height, GLenum format,
               GLenum type, const std::vector<double>& values, const std::vector<bool>& present,
               void* pixels) {
  const int n = pixelComponents(format);
  const int size = pixelTypeSize(type);
  if (pixels == nullptr || n == 0 || size <= 0) return;
  const ImageLayout layout = imageLayout(modes, width, n, size);
  auto* base = static_cast<unsigned char*>(pixels) + layout.first;
  const bool swap = modes.swapBytes;
  const auto w = static_cast<std::size_t>(width);
  for (std::size_t j = 0; j < static_cast<std::size_t>(height); ++j) {
    unsigned char* row = base + j * layout.rowBytes;
    for (std::size_t i = 0; i < w; ++i) {
      if (!present[j * w + i]) continue;
      for (int k = 0; k < n; ++k) {
        const double c = values[(j * w + i) * static_cast<std::size_t>(n) + std::size_t(k)];
        unsigned char* p = row + (i * static_cast<std::size_t>(n) + std::size_t(k)) *
                                     static_cast<std::size_t>(size);
        // (Integers in their type's range, already converted.)
        switch (type) {
          case GL_UNSIGNED_BYTE:
            p[0] = static_cast<unsigned char>(c);
            break;
          case GL_BYTE:
            p[0] = static_cast<unsigned char>(static_cast<signed char>(c));
            break;
          case GL_UNSIGNED_SHORT:
            store(p, static_cast<GLushort>(c), swap);
            break;
          case GL_SHORT:
            store(p, static_cast<GLshort>(c), swap);
            break;
          case GL_UNSIGNED_INT:
            store(p, static_cast<GLuint>(c), swap);
            break;
          case GL_INT:
            store(p, static_cast<GLint>(c), swap);
            break;
          default:
            store(p, static_cast<GLfloat>(c), swap);
            break;
        }
      }
    }
  }
}

}  // namespace lightlab::gl
