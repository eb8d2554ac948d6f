// The pixel paths (GL 2.1 §2.13, §3.6–3.7, §4.3): the pixel store, zoom and transfer, the current
// raster position, glBitmap, glDrawPixels and glCopyPixels — whose fragments go to the pipeline
// as a pixel rectangle, through the fragment stage every primitive shares — and glReadPixels.
// The state is pixels_ (pixel_state.h); the accumulation buffer is context_accum.cpp's.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>

#include "lightlab/gl/context.h"
#include "lightlab/raster/fog.h"

namespace lightlab::gl {

std::array<int, 4> componentOrder(GLenum format) {
  switch (format) {
    case GL_BGRA:
    case GL_BGR:
      return {2, 1, 0, 3};
    case GL_GREEN:
      return {1, 1, 2, 3};
    case GL_BLUE:
      return {2, 1, 2, 3};
    case GL_ALPHA:
      return {3, 1, 2, 3};
    case GL_LUMINANCE_ALPHA:
      return {0, 3, 2, 3};
    default:
      return {0, 1, 2, 3};
  }
}

namespace {

// The destination pixels [begin, end) of a zoomed row or column: those whose centre lies in
// [origin, origin + zoom·n) (or (origin + zoom·n, origin] for a negative zoom), GL 2.1 §3.6.4
// (Mesa's quad, rasterized with the top-left rule, covers the same), clipped to [0, limit).
std::pair<int, int> zoomedSpan(int origin, int n, float zoom, int limit) {
  const double a = origin, b = origin + double(zoom) * n;
  const double lo = std::min(a, b), hi = std::max(a, b);
  // Centres c + 0.5 in [lo, hi): c from ⌈lo − 0.5⌉ to ⌈hi − 0.5⌉ − 1.
  const double first = std::max(std::ceil(lo - 0.5), 0.0);
  const double last = std::min(std::ceil(hi - 0.5), double(limit));
  if (!(first < last)) return {0, 0};
  return {int(first), int(last)};
}

// The source index of destination pixel c (its centre) along a zoomed axis.
int zoomedSource(int c, int origin, float zoom, int n) {
  const double s = std::floor((c + 0.5 - origin) / double(zoom));
  return int(std::clamp(s, 0.0, double(n - 1)));
}

// A colour from n unpacked components of `format` (GL 2.1 §3.6.4's conversion to RGBA: a
// missing colour component 0, a missing alpha 1; luminance into R, G and B).

// v as an int (lround, or floor), first clamped far outside any framebuffer (NaN: 0): glBitmap's
// moves can take the raster position anywhere, and a float beyond int's range would not convert.
int roundedCoordinate(float v) {
  return v == v ? static_cast<int>(std::lround(std::clamp(v, -1.0e9f, 1.0e9f))) : 0;
}
int flooredCoordinate(float v) {
  return v == v ? static_cast<int>(std::floor(std::clamp(v, -1.0e9f, 1.0e9f))) : 0;
}

bool isPackedStoreName(GLenum pname) {
  switch (pname) {
    case GL_PACK_SWAP_BYTES:
    case GL_PACK_LSB_FIRST:
    case GL_PACK_ROW_LENGTH:
    case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS:
    case GL_PACK_ALIGNMENT:
    case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_IMAGES:
      return true;
    default:
      return false;
  }
}

}  // namespace

void Context::pixelStore(GLenum pname, GLint value) {
  if (refuses()) return;
  PixelStoreModes& m = isPackedStoreName(pname) ? pixels_.pack : pixels_.unpack;
  switch (pname) {
    case GL_PACK_SWAP_BYTES:
    case GL_UNPACK_SWAP_BYTES:
      m.swapBytes = value != 0;
      return;
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_LSB_FIRST:
      m.lsbFirst = value != 0;
      return;
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
      if (reject(value != 1 && value != 2 && value != 4 && value != 8, GL_INVALID_VALUE)) return;
      m.alignment = value;
      return;
    case GL_PACK_ROW_LENGTH:
    case GL_UNPACK_ROW_LENGTH:
    case GL_PACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_PIXELS:
    case GL_PACK_IMAGE_HEIGHT:
    case GL_UNPACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_IMAGES:
    case GL_UNPACK_SKIP_IMAGES:
      if (reject(value < 0, GL_INVALID_VALUE)) return;
      break;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
  switch (pname) {
    case GL_PACK_ROW_LENGTH:
    case GL_UNPACK_ROW_LENGTH:
      m.rowLength = value;
      return;
    case GL_PACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_ROWS:
      m.skipRows = value;
      return;
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_PIXELS:
      m.skipPixels = value;
      return;
    case GL_PACK_IMAGE_HEIGHT:
    case GL_UNPACK_IMAGE_HEIGHT:
      m.imageHeight = value;
      return;
    default:
      m.skipImages = value;
      return;
  }
}

void Context::pixelZoom(float x, float y) {
  if (refuses()) return;
  pixels_.zoomX = x;
  pixels_.zoomY = y;
}

void Context::pixelTransfer(GLenum pname, float value) {
  if (refuses()) return;
  PixelTransfer& t = pixels_.transfer;
  switch (pname) {
    case GL_RED_SCALE:
      t.scale.r = value;
      return;
    case GL_GREEN_SCALE:
      t.scale.g = value;
      return;
    case GL_BLUE_SCALE:
      t.scale.b = value;
      return;
    case GL_ALPHA_SCALE:
      t.scale.a = value;
      return;
    case GL_RED_BIAS:
      t.bias.r = value;
      return;
    case GL_GREEN_BIAS:
      t.bias.g = value;
      return;
    case GL_BLUE_BIAS:
      t.bias.b = value;
      return;
    case GL_ALPHA_BIAS:
      t.bias.a = value;
      return;
    case GL_DEPTH_SCALE:
      t.depthScale = value;
      return;
    case GL_DEPTH_BIAS:
      t.depthBias = value;
      return;
    case GL_INDEX_SHIFT:
      t.indexShift = static_cast<GLint>(value);  // Mesa truncates
      return;
    case GL_INDEX_OFFSET:
      t.indexOffset = static_cast<GLint>(value);
      return;
    case GL_MAP_COLOR:
      t.mapColor = value != 0.0f;
      return;
    case GL_MAP_STENCIL:
      t.mapStencil = value != 0.0f;
      return;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

void Context::pixelMap(GLenum map, GLsizei size, const float* values) {
  if (refuses(map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A)) return;
  // Mesa's _mesa_PixelMapfv: the size, then a power of two for the index tables.
  if (reject(size < 1 || size > kMaxPixelMapTable, GL_INVALID_VALUE)) return;
  if (reject(map <= GL_PIXEL_MAP_I_TO_A && (size & (size - 1)) != 0, GL_INVALID_VALUE)) return;
  if (values == nullptr) return;
  std::vector<float>& table = pixels_.maps.tables[std::size_t(map - GL_PIXEL_MAP_I_TO_I)];
  table.assign(values, values + size);
  // store_pixelmap: S_TO_S rounded, I_TO_I as given, the colour tables clamped to [0, 1].
  if (map == GL_PIXEL_MAP_S_TO_S) {
    for (float& v : table) v = std::round(v);
  } else if (map != GL_PIXEL_MAP_I_TO_I) {
    for (float& v : table) v = std::clamp(v, 0.0f, 1.0f);
  }
}

const std::vector<float>* Context::pixelMapTable(GLenum map) {
  if (refuses(map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A)) return nullptr;
  return &pixels_.maps[map];
}

void Context::rasterPos(const glm::vec4& pObject) {
  if (refuses()) return;
  RasterPosition& r = pixels_.raster;
  // The vertex stage glVertex runs: the same transform and the one lighting core.
  const raster::PipelineVertex v = vertexStage(pObject);
  const glm::vec4& clip = v.clip;
  // Clipped as a point against the view volume (GL 2.1 §2.13; Mesa's viewclip_point_*: a
  // coordinate on a plane is inside).
  if (clip.z < -clip.w || clip.z > clip.w || clip.x > clip.w || clip.x < -clip.w ||
      clip.y > clip.w || clip.y < -clip.w) {
    r.valid = false;
    return;
  }
  // And against the enabled user clip planes (GL 2.1 §2.13, §2.12; Mesa's userclip_point: the
  // clip position against each plane in clip space, a negative distance outside).
  if (clipPlanes_.enabled != 0) {
    raster::PipelineState planes;
    toClipSpace(clipPlanes_, projection(), planes);
    for (int i = 0; i < kMaxClipPlanes; ++i) {
      if ((clipPlanes_.enabled & (1u << i)) == 0) continue;
      const glm::vec4& p = planes.clipPlanes[static_cast<std::size_t>(i)];
      if (clip.x * p.x + clip.y * p.y + clip.z * p.z + clip.w * p.w < 0.0f) {
        r.valid = false;
        return;
      }
    }
  }
  const float d = clip.w == 0.0f ? 1.0f : 1.0f / clip.w;
  const raster::PixelRect& vp = viewport_.box;
  const float sx = float(vp.width) / 2.0f, sy = float(vp.height) / 2.0f;
  const auto n = static_cast<float>(viewport_.depthNear);
  const auto f = static_cast<float>(viewport_.depthFar);
  r.window = {clip.x * d * sx + (float(vp.x) + sx), clip.y * d * sy + (float(vp.y) + sy),
              clip.z * d * ((f - n) / 2.0f) + (n + f) / 2.0f, clip.w};
  r.distance = std::sqrt(glm::dot(v.pEye, v.pEye));
  if (lighting_.enabled) {
    r.color = v.front;
    r.secondary = glm::vec4(v.frontSecondary, 0.0f);
  } else {
    r.color = current_.color;  // unclamped, as Mesa keeps it (the fragments clamp)
    r.secondary = glm::vec4(0.0f);
  }
  // Texgen applies to the raster position as to a vertex (GL 2.1 §2.13; Mesa's rastpos.c).
  r.texcoord = textureMatrix() * (texturing_.anyGen()
                                      ? generatedTexcoord(pObject, modelview() * pObject, v.nEye)
                                      : current_.texcoord);
  r.valid = true;
  // In GL_SELECT a valid raster position is a hit at its window z (Mesa's _mesa_RasterPos).
  selectRasterPosition(r.window.z);
}

void Context::drawPixelFragments(std::shared_ptr<raster::PixelFragments> fragments) {
  if (!pipeline_ || fragments->width <= 0 || fragments->height <= 0) return;
  drawShadowed();  // what was recorded comes first
  ++framebufferWrites_;
  // The draw's per-fragment state, but not clipped to the viewport (only the raster position
  // is) and unlit. Texturing and fog take the raster position's texture coordinates (s/q, t/q
  // as a vertex's) and its eye distance (GL 2.1 §3.6.5, §3.7).
  raster::PipelineState s = pipelineState(true);
  s.scissor =
      raster_.scissorTest ? std::optional<raster::PixelRect>(raster_.scissor) : std::nullopt;
  const RasterPosition& r = pixels_.raster;
  const float q = r.texcoord.q;
  fragments->st = q != 0.0f && q != 1.0f ? glm::vec2(r.texcoord) / q : glm::vec2(r.texcoord);
  fragments->fog = s.fog ? raster::fogFactor(*s.fog, r.distance) : 1.0f;
  s.shadeMode = raster::ShadeMode::Smooth;
  s.lighting = nullptr;
  s.shadows = nullptr;
  s.shares = raster::PipelineState::Shares::Off;
  s.cull = CullMode::None;
  pipeline_->setState(s);
  pipeline_->pixels(std::move(fragments));
}

GLenum Context::drawPixelsError(GLenum format, GLenum type) const {
  const int n = pixelComponents(format);
  const int size = pixelTypeSize(type);
  if (size < 0) return GL_INVALID_ENUM;
  if (type == GL_BITMAP && format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX)
    return GL_INVALID_ENUM;
  if (n == 0) return GL_INVALID_ENUM;
  // STENCIL_INDEX needs a stencil buffer, DEPTH_COMPONENT the depth buffer.
  if ((format == GL_STENCIL_INDEX && stencilBits_ == 0) ||
      (format == GL_DEPTH_COMPONENT && depthBits_ == 0))
    return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

void Context::drawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                         const std::vector<float>& values) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  if (const GLenum e = drawPixelsError(format, type); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  const RasterPosition& r = pixels_.raster;
  const int n = pixelComponents(format);
  // (A list compiled where the arguments were invalid holds no pixels: nothing to draw.)
  if (values.size() < std::size_t(width) * std::size_t(height) * std::size_t(n)) return;
  if (!r.valid) return;  // no-op, not an error
  // Outside GL_RENDER: a feedback token and the raster position, nothing drawn (Mesa).
  if (select_.mode != GL_RENDER) {
    feedbackRasterPosition(GL_DRAW_PIXEL_TOKEN, r.window, r.color, r.texcoord);
    return;
  }
  if (width == 0 || height == 0 || !pipeline_) return;
  const PixelTransfer& t = pixels_.transfer;
  if (format == GL_STENCIL_INDEX) {
    drawStencil(width, height, values);
    return;
  }
  const bool depth = format == GL_DEPTH_COMPONENT;
  // Mesa rounds the raster position to the rectangle's origin.
  const int x0 = roundedCoordinate(r.window.x), y0 = roundedCoordinate(r.window.y);
  const auto [c0, c1] = zoomedSpan(x0, width, pixels_.zoomX, framebuffer_->width);
  const auto [r0, r1] = zoomedSpan(y0, height, pixels_.zoomY, framebuffer_->height);
  if (c0 >= c1 || r0 >= r1) return;
  auto out = std::make_shared<raster::PixelFragments>();
  out->x = c0, out->y = r0, out->width = c1 - c0, out->height = r1 - r0;
  out->color = r.color + r.secondary;
  out->z = r.window.z;
  const std::size_t count = std::size_t(out->width) * std::size_t(out->height);
  if (depth) {
    out->depths.resize(count);
  } else {
    out->colors.resize(count);
  }
  std::vector<int> sourceColumn(std::size_t(out->width));
  for (int c = c0; c < c1; ++c)
    sourceColumn[std::size_t(c - c0)] = zoomedSource(c, x0, pixels_.zoomX, width);
  for (int row = r0; row < r1; ++row) {
    const int j = zoomedSource(row, y0, pixels_.zoomY, height);
    for (int c = c0; c < c1; ++c) {
      const int i = sourceColumn[std::size_t(c - c0)];
      const float* p =
          &values[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * std::size_t(n)];
      const std::size_t at = std::size_t(row - r0) * std::size_t(out->width) + std::size_t(c - c0);
      if (depth) {
        // GL 2.1 §3.6.4: scaled and biased, then clamped to [0, 1].
        out->depths[at] = std::clamp(p[0] * t.depthScale + t.depthBias, 0.0f, 1.0f);
      } else {
        glm::vec4 rgba;
        if (format == GL_COLOR_INDEX) {
          // Shifted and offset, then to RGBA by the I_TO_* maps; no scale, bias or
          // GL_MAP_COLOR after (Mesa's _mesa_unpack_color_span_float).
          rgba = pixels_.maps.indexToRgba(shiftedIndex(t, std::int64_t(p[0])));
        } else {
          rgba = pixelToRgba(format, p) * t.scale + t.bias;
          if (t.mapColor) rgba = pixels_.maps.mapColor(rgba);
        }
        out->colors[at] = clamp01(rgba);
      }
    }
  }
  drawPixelFragments(std::move(out));
}

void Context::bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove,
                     float ymove, const std::vector<float>& bits) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  RasterPosition& r = pixels_.raster;
  // An invalid raster position: nothing drawn and no advance (GL 2.1 §3.7, Mesa).
  if (!r.valid) return;
  // GL_FEEDBACK: the token and the raster position; GL_SELECT: nothing (GL 2.1 §5.2). Both
  // still move the raster position.
  feedbackRasterPosition(GL_BITMAP_TOKEN, r.window, r.color, r.texcoord);
  if (select_.mode == GL_RENDER && width > 0 && height > 0 && pipeline_ &&
      bits.size() >= std::size_t(width) * std::size_t(height)) {
    // Mesa's origin: ⌊x_r − x_o⌋ with an epsilon of 1e-4 (GL 2.1 §3.7 has no epsilon).
    const int x = flooredCoordinate(r.window.x + 0.0001f - xorig);
    const int y = flooredCoordinate(r.window.y + 0.0001f - yorig);
    const int c0 = std::max(x, 0), r0 = std::max(y, 0);
    const auto c1 =
        static_cast<int>(std::min<std::int64_t>(std::int64_t{x} + width, framebuffer_->width));
    const auto r1 =
        static_cast<int>(std::min<std::int64_t>(std::int64_t{y} + height, framebuffer_->height));
    if (c0 < c1 && r0 < r1) {
      auto out = std::make_shared<raster::PixelFragments>();
      out->x = c0, out->y = r0, out->width = c1 - c0, out->height = r1 - r0;
      out->color = r.color + r.secondary;
      out->z = r.window.z;
      out->covered.resize(std::size_t(out->width) * std::size_t(out->height));
      for (int j = r0; j < r1; ++j) {
        for (int i = c0; i < c1; ++i) {
          const float bit = bits[std::size_t(j - y) * std::size_t(width) + std::size_t(i - x)];
          out->covered[std::size_t(j - r0) * std::size_t(out->width) + std::size_t(i - c0)] =
              bit != 0.0f ? 1 : 0;
        }
      }
      drawPixelFragments(std::move(out));
    }
  }
  r.window.x += xmove;
  r.window.y += ymove;
}

void Context::copyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  if (reject(type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL, GL_INVALID_ENUM)) return;
  if (reject((type == GL_STENCIL && stencilBits_ == 0) || (type == GL_DEPTH && depthBits_ == 0),
             GL_INVALID_OPERATION))
    return;
  if (!pixels_.raster.valid) return;
  if (select_.mode != GL_RENDER) {
    const RasterPosition& r = pixels_.raster;
    feedbackRasterPosition(GL_COPY_PIXEL_TOKEN, r.window, r.color, r.texcoord);
    return;
  }
  if (width == 0 || height == 0 || !pipeline_) return;
  raster::Framebuffer* fb = framebuffer();
  if (type == GL_STENCIL) {
    // The stencil indices as glDrawPixels(GL_STENCIL_INDEX) takes them (outside: 0).
    std::vector<float> indices(std::size_t(width) * std::size_t(height), 0.0f);
    for (GLsizei j = 0; j < height; ++j) {
      const std::int64_t sy = std::int64_t{y} + j;
      if (sy < 0 || sy >= fb->height) continue;
      for (GLsizei i = 0; i < width; ++i) {
        const std::int64_t sx = std::int64_t{x} + i;
        if (sx < 0 || sx >= fb->width) continue;
        indices[std::size_t(j) * std::size_t(width) + std::size_t(i)] =
            fb->stencil[std::size_t(sy) * std::size_t(fb->width) + std::size_t(sx)];
      }
    }
    drawStencil(width, height, indices);
    return;
  }
  const bool depth = type == GL_DEPTH;
  // The source as glDrawPixels would take it: RGBA8 as c/255 (Mesa's unpacking), depth quantized
  // to the buffer's bits. Source pixels outside the framebuffer (undefined in GL) are (0, 0, 0, 0)
  // and depth 0, as Mesa's blit reads them.
  const int n = depth ? 1 : 4;
  const auto w = std::size_t(width), h = std::size_t(height);
  std::vector<float> values(w * h * std::size_t(n), 0.0f);
  const double depthMax = std::ldexp(1.0, depthBits_) - 1.0;
  for (std::size_t j = 0; j < h; ++j) {
    const std::int64_t sy = std::int64_t{y} + std::int64_t(j);
    if (sy < 0 || sy >= fb->height) continue;
    for (std::size_t i = 0; i < w; ++i) {
      const std::int64_t sx = std::int64_t{x} + std::int64_t(i);
      if (sx < 0 || sx >= fb->width) continue;
      const std::size_t at = std::size_t(sy) * std::size_t(fb->width) + std::size_t(sx);
      float* v = &values[(j * w + i) * std::size_t(n)];
      if (depth) {
        v[0] = static_cast<float>(std::round(double(fb->depth[at]) * depthMax) * (1.0 / depthMax));
      } else {
        for (int k = 0; k < 4; ++k) v[k] = float(fb->color[at][k]) * (1.0f / 255.0f);
      }
    }
  }
  drawPixels(width, height, depth ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT, values);
}

namespace {

// An index (stencil) as `type` in memory: the low bits of its unsigned value for the integer
// types, the value for GL_FLOAT.
double indexAs(std::int64_t index, GLenum type) {
  const auto u = static_cast<std::uint32_t>(index);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return std::uint8_t(u);
    case GL_BYTE:
      return std::int8_t(u & 0x7fu);  // Mesa's _mesa_pack_stencil_span: the low 7 bits
    case GL_UNSIGNED_SHORT:
      return std::uint16_t(u);
    case GL_SHORT:
      return std::int16_t(std::uint16_t(u));
    case GL_UNSIGNED_INT:
      return u;
    case GL_INT:
      return std::int32_t(u);
    default:
      return double(u);
  }
}

// What Mesa's glReadPixels stores for an 8-bit unorm component x as `type` without pixel transfer
// (util/format_utils.h's integer conversions: bit replication up, rounding division down).
double fromUnorm8(std::uint32_t x, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return x;
    case GL_BYTE:
      return (127 * x + 127) / 255;  // _mesa_unorm_to_snorm(x, 8, 8)
    case GL_UNSIGNED_SHORT:
      return 257 * x;
    case GL_SHORT:
      return 128 * x + (x >> 1);  // EXTEND_NORMALIZED_INT(x, 8, 15)
    case GL_UNSIGNED_INT:
      return double(16843009u * x);
    case GL_INT:
      return double(8421504u * x + (x >> 1));  // EXTEND_NORMALIZED_INT(x, 8, 31)
    default:
      return double(float(x) * (1.0f / 255.0f));
  }
}

// A float component c as `type` the way Mesa converts it after pixel transfer or for luminance
// (_mesa_float_to_unorm / _snorm: clamped, c·max in float, rounded half to even, stored in the
// type's width — for the 32-bit types max rounds up to 2^32 or 2^31 in float, so that exactly 1
// wraps around to 0 or −2^31 there, as in Mesa; above 1 gives the maximum).
double fromFloat(float c, GLenum type) {
  auto unorm = [&](double max) {
    if (c < 0.0f) return 0.0;
    if (c > 1.0f) return max;
    const double r = std::nearbyint(double(c * static_cast<float>(max)));
    return max == 4294967295.0 ? double(std::uint32_t(std::uint64_t(r))) : r;
  };
  auto snorm = [&](double max) {
    if (c < -1.0f) return -max;
    if (c > 1.0f) return max;
    const double r = std::nearbyint(double(c * static_cast<float>(max)));
    return max == 2147483647.0 ? double(std::int32_t(std::uint32_t(std::int64_t(r)))) : r;
  };
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return unorm(255.0);
    case GL_BYTE:
      return snorm(127.0);
    case GL_UNSIGNED_SHORT:
      return unorm(65535.0);
    case GL_SHORT:
      return snorm(32767.0);
    case GL_UNSIGNED_INT:
      return unorm(4294967295.0);
    case GL_INT:
      return snorm(2147483647.0);
    default:
      return c;
  }
}

// A depth value d (from the buffer's b-bit integer zb) as `type`, as Mesa's _mesa_pack_depth_span
// converts it (truncating macros; GL_UNSIGNED_SHORT rounded half to even), GL_UNSIGNED_INT
// without depth transfer by bit replication (read_uint_depth_pixels).
double depthAs(float d, std::uint32_t zb, int bits, bool transfer, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return static_cast<std::uint8_t>(static_cast<std::int32_t>(d * 255.0f));
    case GL_BYTE:
      return (static_cast<std::int32_t>(255.0f * d) - 1) / 2;
    case GL_UNSIGNED_SHORT:
      return std::nearbyint(d * 65535.0f);
    case GL_SHORT:
      return (static_cast<std::int32_t>(65535.0f * d) - 1) / 2;
    case GL_UNSIGNED_INT:
      if (!transfer) {
        std::uint64_t z = zb, filled = bits;
        while (filled < 32) z = z << bits | zb, filled += std::uint64_t(bits);
        return double(std::uint32_t(z >> (filled - 32)));
      }
      return double(static_cast<std::uint32_t>(double(d) * 4294967295.0));
    case GL_INT:
      return static_cast<std::int32_t>(2147483647.0 * double(d));
    default:
      return d;
  }
}

}  // namespace

void Context::readPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                         GLenum type, void* pixels) {
  if (refuses(width < 0 || height < 0, GL_INVALID_VALUE)) return;
  const int size = pixelTypeSize(type);
  if (reject(size < 0, GL_INVALID_ENUM)) return;
  if (reject(type == GL_BITMAP && format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX,
             GL_INVALID_ENUM))
    return;
  const int n = pixelComponents(format);
  // Mesa reports an unknown format with a valid type as GL_INVALID_OPERATION (GL:
  // GL_INVALID_ENUM); colour indices need colour-index mode, stencil a stencil buffer.
  if (reject(n == 0 || format == GL_COLOR_INDEX ||
                 (format == GL_STENCIL_INDEX && stencilBits_ == 0) ||
                 (format == GL_DEPTH_COMPONENT && depthBits_ == 0),
             GL_INVALID_OPERATION))
    return;
  raster::Framebuffer* fb = framebuffer();
  if (!fb || pixels == nullptr || width == 0 || height == 0) return;
  const bool depth = format == GL_DEPTH_COMPONENT;
  const bool stencil = format == GL_STENCIL_INDEX;
  const auto w = std::size_t(width), h = std::size_t(height);
  std::vector<double> values(w * h * std::size_t(n), 0.0);
  std::vector<bool> present(w * h, false);
  const double depthMax = std::ldexp(1.0, depthBits_) - 1.0;
  const PixelTransfer& t = pixels_.transfer;
  const bool depthTransfer = t.depthScale != 1.0f || t.depthBias != 0.0f;
  // Colours go through floats with pixel transfer and for luminance (L = R + G + B, clamped:
  // GL 2.1 §4.3.2), else straight from the 8-bit buffer.
  const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
  const bool viaFloat = !t.identity() || luminance;
  const std::array<int, 4> order = componentOrder(format);
  // Rows go out bottom first (GL 2.1 §4.3.2); pixels outside the framebuffer are left as they are
  // (their values are undefined in GL), and not visited: the loops run over the rectangle's part
  // inside the framebuffer only, whatever its size.
  auto inside = [](GLint origin, GLsizei extent, int limit) {
    const std::int64_t from = std::max<std::int64_t>(0, -std::int64_t{origin});
    const std::int64_t to = std::min<std::int64_t>(extent, std::int64_t{limit} - origin);
    return std::pair{std::size_t(from), std::size_t(std::max(from, to))};
  };
  const auto [j0, j1] = inside(y, height, fb->height);
  const auto [i0, i1] = inside(x, width, fb->width);
  for (std::size_t j = j0; j < j1; ++j) {
    for (std::size_t i = i0; i < i1; ++i) {
      const std::size_t at = (std::size_t(y) + j) * std::size_t(fb->width) + std::size_t(x) + i;
      double* v = &values[(j * w + i) * std::size_t(n)];
      present[j * w + i] = true;
      if (stencil) {
        // Shifted, offset and mapped (GL_MAP_STENCIL), then stored in the type (Mesa's
        // _mesa_pack_stencil_span: an 8-bit value, its low 7 bits for GL_BYTE).
        // (Mesa's _mesa_apply_stencil_transfer_ops works on the 8-bit values: each step wraps.)
        std::int64_t sv = shiftedIndex(t, fb->stencil[at]) & 0xff;
        if (t.mapStencil) sv = pixels_.maps.mapStencil(sv) & 0xff;
        v[0] = indexAs(sv, type);
        continue;
      }
      if (depth) {
        // The buffer's integer as Mesa's depth buffer stores it, read back as a float.
        const double zb = std::round(static_cast<double>(fb->depth[at]) * depthMax);
        float d = static_cast<float>(zb * (1.0 / depthMax));  // as util_format unpacks it
        if (depthTransfer) d = std::clamp(d * t.depthScale + t.depthBias, 0.0f, 1.0f);
        v[0] = depthAs(d, std::uint32_t(zb), depthBits_, depthTransfer, type);
        continue;
      }
      const glm::u8vec4 c8 = fb->color[at];
      // The components in the format's order, as 8-bit values or as floats.
      if (!viaFloat) {
        for (int k = 0; k < n; ++k) v[k] = fromUnorm8(c8[order[k]], type);
        continue;
      }
      glm::vec4 c = glm::vec4(c8) * (1.0f / 255.0f);
      // Mesa converts the transferred colour unclamped to the integer types (which clamp), and
      // clamped to GL_FLOAT and for luminance.
      if (!t.identity()) {
        c = c * t.scale + t.bias;
        if (t.mapColor) c = pixels_.maps.mapColor(c);
      }
      if (type == GL_FLOAT || luminance) c = clamp01(c);
      float f[4] = {c[order[0]], c[order[1]], c[order[2]], c[order[3]]};
      if (luminance) f[0] = std::min(c.r + c.g + c.b, 1.0f);
      for (int k = 0; k < n; ++k) v[k] = fromFloat(f[k], type);
    }
  }
  packImage(pixels_.pack, width, height, format, type, values, present, pixels);
}

void Context::drawStencil(GLsizei width, GLsizei height, const std::vector<float>& indices) {
  // GL 2.1 §3.6.4, §4.3.1: each index shifted and offset, mapped by S_TO_S under
  // GL_MAP_STENCIL, its low 8 bits written to the stencil buffer at the zoomed rectangle,
  // under the scissor test and the stencil write mask (no other fragment operation).
  drawShadowed();
  raster::Framebuffer* fb = framebuffer();
  if (fb == nullptr || fb->stencil.empty()) return;
  ++framebufferWrites_;
  const RasterPosition& r = pixels_.raster;
  const PixelTransfer& t = pixels_.transfer;
  const int x0 = roundedCoordinate(r.window.x), y0 = roundedCoordinate(r.window.y);
  auto [c0, c1] = zoomedSpan(x0, width, pixels_.zoomX, fb->width);
  auto [r0, r1] = zoomedSpan(y0, height, pixels_.zoomY, fb->height);
  if (raster_.scissorTest) {
    const raster::PixelRect& b = raster_.scissor;
    c0 = std::max(c0, b.x), r0 = std::max(r0, b.y);
    c1 = int(std::min<std::int64_t>(c1, std::int64_t{b.x} + b.width));
    r1 = int(std::min<std::int64_t>(r1, std::int64_t{b.y} + b.height));
  }
  const auto mask = static_cast<std::uint8_t>(fragment_.stencilWriteMask & 0xffu);
  for (int row = r0; row < r1; ++row) {
    const int j = zoomedSource(row, y0, pixels_.zoomY, height);
    for (int c = c0; c < c1; ++c) {
      const int i = zoomedSource(c, x0, pixels_.zoomX, width);
      std::int64_t sv = shiftedIndex(
          t, std::int64_t(indices[std::size_t(j) * std::size_t(width) + std::size_t(i)]));
      if (t.mapStencil) sv = pixels_.maps.mapStencil(sv);
      std::uint8_t& d = fb->stencil[std::size_t(row) * std::size_t(fb->width) + std::size_t(c)];
      d = static_cast<std::uint8_t>((d & ~mask) | (static_cast<std::uint8_t>(sv) & mask));
    }
  }
}

void Context::getTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  if (refuses(target != GL_TEXTURE_1D && target != GL_TEXTURE_2D)) return;
  if (reject(level < 0 || level >= kMaxTextureLevels, GL_INVALID_VALUE)) return;
  const int n = pixelComponents(format);
  if (reject(n == 0 || pixelTypeSize(type) <= 0, GL_INVALID_ENUM)) return;
  if (reject(format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX, GL_INVALID_OPERATION)) {
    return;
  }
  const TextureObject& t = *boundTextureObject(target);
  const auto k = static_cast<std::size_t>(level);
  if (k >= t.levels.size() || t.levels[k].width == 0 || pixels == nullptr ||
      format == GL_COLOR_INDEX)
    return;
  const TextureImage& l = t.levels[k];
  const auto w = std::size_t(l.width), h = std::size_t(l.height);
  // The texels as Mesa's texture formats hold them, rebased to RGBA (GL 3.0 table 3.19's
  // texture-to-pixel mapping): L and I are red, alpha 1 where the base has none.
  const TextureFormat base = baseFormatOf(l.internalFormat);
  const std::array<int, 4> order = componentOrder(format);
  std::vector<double> values(w * h * std::size_t(n));
  const std::vector<bool> present(w * h, true);
  for (std::size_t at = 0; at < w * h; ++at) {
    glm::u8vec4 c = l.texels[at];
    switch (base) {
      case TextureFormat::Luminance:
      case TextureFormat::Intensity:
        c = {c.r, 0, 0, 255};
        break;
      case TextureFormat::LuminanceAlpha:
        c = {c.r, 0, 0, c.a};
        break;
      case TextureFormat::Alpha:
        c = {0, 0, 0, c.a};
        break;
      case TextureFormat::Rgb:
        c.a = 255;
        break;
      case TextureFormat::Rgba:
        break;
    }
    for (int q = 0; q < n; ++q)
      values[at * std::size_t(n) + std::size_t(q)] = fromUnorm8(c[order[q]], type);
  }
  packImage(pixels_.pack, l.width, l.height, format, type, values, present, pixels);
}

}  // namespace lightlab::gl
