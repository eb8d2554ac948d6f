// The pixel state of a Context (GL 2.1 tables 6.17–6.20, 6.5's raster position, 6.24's accum
// clear value): the pixel store modes, zoom and transfer, the current raster position, and the
// accumulation buffer; with the unpacking and packing of client pixel rectangles (GL 2.1
// §3.6.4, §4.3.2) that glDrawPixels, glBitmap, glTexImage2D and glReadPixels share.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec4.hpp>

namespace lightlab::gl {

/// glPixelStore's modes of one direction (pack or unpack), GL 2.1 table 6.17–6.18.
struct PixelStoreModes {
  bool swapBytes = false;
  bool lsbFirst = false;
  GLint rowLength = 0;  ///< 0: the image's width
  GLint skipRows = 0;
  GLint skipPixels = 0;
  GLint alignment = 4;                    ///< 1, 2, 4 or 8
  GLint imageHeight = 0, skipImages = 0;  ///< GL 1.2's, for 3D images: stored and reported
};

/// The current raster position (GL 2.1 §2.13, table 6.5): window coordinates with the clip w,
/// validity, and the colour, texture coordinates and eye distance taken with it.
struct RasterPosition {
  glm::vec4 window{0.0f, 0.0f, 0.0f, 1.0f};  ///< x, y, z window; w: the clip w
  bool valid = true;
  glm::vec4 color{1.0f};      ///< lit or the current colour, unclamped as Mesa keeps it
  glm::vec4 secondary{0.0f};  ///< the lit secondary colour (the separate specular sum)
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};
  float distance = 0.0f;  ///< |eye position| (Mesa's GL_CURRENT_RASTER_DISTANCE)
};

/// GL_MAX_PIXEL_MAP_TABLE (Mesa's MAX_PIXEL_MAP_TABLE).
inline constexpr int kMaxPixelMapTable = 256;

/// glPixelMap's ten tables (GL 2.1 §3.6.3, table 6.20), GL_PIXEL_MAP_I_TO_I to
/// GL_PIXEL_MAP_A_TO_A: each 1 to kMaxPixelMapTable values, initially one 0. Stored as Mesa's
/// store_pixelmap stores them: colour tables clamped to [0, 1], S_TO_S rounded, I_TO_I as given.
struct PixelMaps {
  std::array<std::vector<float>, 10> tables{
      {{0.0f}, {0.0f}, {0.0f}, {0.0f}, {0.0f}, {0.0f}, {0.0f}, {0.0f}, {0.0f}, {0.0f}}};
  /// The table of `map` (GL_PIXEL_MAP_I_TO_I ... GL_PIXEL_MAP_A_TO_A).
  const std::vector<float>& operator[](GLenum map) const {
    return tables[static_cast<std::size_t>(map - GL_PIXEL_MAP_I_TO_I)];
  }
  /// GL_MAP_COLOR's lookup of an RGBA colour: each component clamped to [0, 1], times the size
  /// of its table less 1, rounded (Mesa's _mesa_map_rgba).
  glm::vec4 mapColor(const glm::vec4& c) const;
  /// A colour index to RGBA through I_TO_R ... I_TO_A, the index masked by the size less 1
  /// (GL 2.1 §3.6.5, Mesa's _mesa_map_ci_to_rgba): in RGBA mode whatever GL_MAP_COLOR says.
  glm::vec4 indexToRgba(std::int64_t index) const;
  /// GL_MAP_STENCIL's lookup: S_TO_S at the index masked by the size less 1.
  std::int64_t mapStencil(std::int64_t index) const;
};

/// glPixelTransfer's scales and biases, index shift and offset, GL_MAP_COLOR and GL_MAP_STENCIL.
struct PixelTransfer {
  glm::vec4 scale{1.0f}, bias{0.0f};
  float depthScale = 1.0f, depthBias = 0.0f;
  GLint indexShift = 0, indexOffset = 0;
  /// GL_MAP_COLOR: colours through the R_TO_R ... A_TO_A maps; GL_MAP_STENCIL: stencil
  /// indices through S_TO_S.
  bool mapColor = false, mapStencil = false;
  bool identity() const {
    return scale == glm::vec4(1.0f) && bias == glm::vec4(0.0f) && depthScale == 1.0f &&
           depthBias == 0.0f && !mapColor;
  }
};

/// The accumulation buffer as Mesa's OSMesa keeps it (PIPE_FORMAT_R16G16B16A16_SNORM: 16-bit
/// signed integers for [−1, 1], 32767 being 1), empty without accum bits.
struct AccumBuffer {
  int bits = 0;  ///< per channel: 16 when the context asked for any, else 0
  glm::vec4 clear{0.0f};
  int width = 0, height = 0;
  std::vector<glm::i16vec4> values;  ///< row 0 at the bottom
};

/// All of it: one member of Context.
struct PixelAttrib {
  PixelStoreModes pack, unpack;
  float zoomX = 1.0f, zoomY = 1.0f;
  PixelTransfer transfer;
  RasterPosition raster;
  AccumBuffer accum;
  PixelMaps maps;  ///< in no attribute group (GL 2.1 table 6.20), as in Mesa
};

/// An index (colour or stencil) after GL_INDEX_SHIFT and GL_INDEX_OFFSET (GL 2.1 §3.6.5: a
/// shift left, or right when negative, then the offset added), as Mesa's integer arithmetic.
std::int64_t shiftedIndex(const PixelTransfer& t, std::int64_t index);

/// Components per pixel of a format glDrawPixels, glReadPixels, glTexImage and glGetTexImage
/// take (GL_RGBA 4 ... GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE, GL_DEPTH_COMPONENT,
/// GL_STENCIL_INDEX, GL_COLOR_INDEX 1), 0 for any other (each command then refuses the
/// formats it does not take, as Mesa's _mesa_error_check_format_and_type and its callers).
int pixelComponents(GLenum format);
/// A colour group of `format` (pixelComponents(format) floats at c) expanded to RGBA (GL 2.1
/// §3.6.5: L to R = G = B, missing colour 0, missing alpha 1); GL_COLOR_INDEX gives 0 (its
/// maps convert it: PixelMaps::indexToRgba).
glm::vec4 pixelToRgba(GLenum format, const float* c);
/// Bytes of one component of `type` (GL_BITMAP: 0), or −1 for a type pixels do not take.
int pixelTypeSize(GLenum type);

/// Where a client image of width × height pixels of n components of `size` bytes each lies
/// under `modes` (GL 2.1 §3.6.4): the byte offset of pixel (0, 0) and the bytes between rows.
/// GL_BITMAP (size 0): rows of ⌈l/8⌉ bytes, and the first pixel's bit offset in `bitOffset`.
struct ImageLayout {
  std::size_t first = 0;
  std::size_t rowBytes = 0;
  int bitOffset = 0;
};
ImageLayout imageLayout(const PixelStoreModes& modes, GLsizei width, int n, int size);

/// Reads width × height pixels of `format`/`type` (valid, pixelComponents(format) > 0) from
/// `pixels` under `modes`: n = pixelComponents(format) floats per pixel, row 0 first. Colour
/// components and depth from integer types are normalized as GL 2.1 table 2.9 converts them;
/// GL_STENCIL_INDEX and GL_COLOR_INDEX values stay integers. GL_BITMAP gives 0 or 1.
std::vector<float> unpackImage(const PixelStoreModes& modes, GLsizei width, GLsizei height,
                               GLenum format, GLenum type, const void* pixels);

/// Writes n components per pixel (values row 0 first, each already converted to `type`: an
/// integer in its range, or a float; `present` false: the pixel is left as it is in memory) to
/// `pixels` as `format`/`type` under `modes` (GL 2.1 §4.3.2's layout, byte swapping included).
void packImage(const PixelStoreModes& modes, GLsizei width, GLsizei height, GLenum format,
               GLenum type, const std::vector<double>& values, const std::vector<bool>& present,
               void* pixels);

}  // namespace lightlab::gl
