// Texture objects (GL 2.1 §3.8): names, binding (1D and 2D), glTexImage's unpacking into RGBA8
// in the texture's base format, sub-images and copies from the framebuffer, proxies, filter,
// wrap and border parameters, the texture environment, texgen, the queries, and the
// raster::Texture the pipeline samples once the enabled texture is complete.
#include "lightlab/gl/context.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace lightlab::gl {

namespace {

bool isTextureTarget(GLenum target) {
  return target == GL_TEXTURE_1D || target == GL_TEXTURE_2D;
}

bool isProxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
}

}  // namespace

void Context::genTextures(GLsizei n, GLuint* names) {
  if (refuses(n < 0, GL_INVALID_VALUE)) return;
  if (names == nullptr) return;  // as Mesa's create_textures
  for (GLsizei k = 0; k < n; ++k) {
    GLuint name = shared_->lastTextureName + 1;
    while (shared_->textures.count(name) != 0) ++name;
    shared_->lastTextureName = name;
    shared_->textures.try_emplace(name);
    names[k] = name;
  }
}

void Context::deleteTextures(GLsizei n, const GLuint* names) {
  if (refuses(n < 0, GL_INVALID_VALUE)) return;
  if (names == nullptr) return;  // as Mesa's delete_textures
  for (GLsizei k = 0; k < n; ++k) {
    if (names[k] == 0) continue;
    shared_->textures.erase(names[k]);
    // GL 2.1 §3.8.12: a deleted bound texture's binding reverts to 0.
    if (texturing_.bound == names[k]) texturing_.bound = 0;
    if (texturing_.bound1D == names[k]) texturing_.bound1D = 0;
  }
}

void Context::bindTexture(GLenum target, GLuint name) {
  if (refuses(!isTextureTarget(target))) return;
  if (name != 0) {
    TextureObject& t = shared_->textures[name];
    // GL 2.1 §3.8.12: an object keeps the target of its first binding.
    if (reject(t.target != 0 && t.target != target, GL_INVALID_OPERATION)) return;
    t.target = target;
    t.bound = true;
  }
  (target == GL_TEXTURE_1D ? texturing_.bound1D : texturing_.bound) = name;
}

bool Context::isTexture(GLuint name) const {
  auto it = shared_->textures.find(name);
  return name != 0 && it != shared_->textures.end() && it->second.bound;
}

TextureObject* Context::boundTextureObject(GLenum target) {
  switch (target) {
    case GL_TEXTURE_2D:
      return &shared_->textures[texturing_.bound];
    case GL_TEXTURE_1D:
      return texturing_.bound1D == 0 ? &shared_->default1D : &shared_->textures[texturing_.bound1D];
    case GL_PROXY_TEXTURE_1D:
      return &texturing_.proxy1D;
    case GL_PROXY_TEXTURE_2D:
      return &texturing_.proxy2D;
    default:
      return nullptr;
  }
}

std::vector<glm::u8vec4> Context::unpackTexImage(GLsizei width, GLsizei height, GLenum format,
                                                 const void* pixels,
                                                 const PixelStoreModes* modes) const {
  const int n = pixelComponents(format);
  std::vector<glm::u8vec4> texels(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::u8vec4(0));
  if (pixels == nullptr) return texels;
  // Under every unpack mode (GL 2.1 §3.6.4); one byte a component, so no byte swapping.
  const ImageLayout layout = imageLayout(modes ? *modes : pixels_.unpack, width, n, 1);
  const auto* src = static_cast<const unsigned char*>(pixels) + layout.first;
  for (GLsizei y = 0; y < height; ++y) {
    const unsigned char* row = src + static_cast<std::size_t>(y) * layout.rowBytes;
    for (GLsizei x = 0; x < width; ++x) {
      const unsigned char* p = row + static_cast<std::size_t>(x) * static_cast<std::size_t>(n);
      glm::u8vec4 t(0, 0, 0, 255);
      switch (format) {
        case GL_RGBA:
          t = {p[0], p[1], p[2], p[3]};
          break;
        case GL_BGRA:
          t = {p[2], p[1], p[0], p[3]};
          break;
        case GL_RGB:
          t = {p[0], p[1], p[2], 255};
          break;
        case GL_BGR:
          t = {p[2], p[1], p[0], 255};
          break;
        case GL_LUMINANCE_ALPHA:
          t = {p[0], p[0], p[0], p[1]};
          break;
        case GL_LUMINANCE:
          t = {p[0], p[0], p[0], 255};
          break;
        case GL_ALPHA:
          t = {255, 255, 255, p[0]};
          break;
        case GL_RED:
          t = {p[0], 0, 0, 255};
          break;
        case GL_GREEN:
          t = {0, p[0], 0, 255};
          break;
        case GL_BLUE:
          t = {0, 0, p[0], 255};
          break;
        default:
          break;
      }
      texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
             static_cast<std::size_t>(x)] = t;
    }
  }
  return texels;
}

std::vector<glm::u8vec4> Context::unpackTexImage(GLsizei width, GLsizei height, GLenum format,
                                                 GLenum type, const void* pixels) const {
  const PixelTransfer& transfer = pixels_.transfer;
  if (format == GL_COLOR_INDEX || !transfer.identity()) {
    // Through floats, with pixel transfer (Mesa's texstore: _mesa_make_temp_float_image under
    // the image transfer state): colour indices shifted, offset and converted by the I_TO_*
    // maps; colours scaled, biased and mapped (GL_MAP_COLOR); then clamped and rounded to
    // 8 bits half to even (_mesa_float_to_unorm). Null pixels: zero texels.
    const std::size_t count = std::size_t(width) * std::size_t(height);
    std::vector<glm::u8vec4> texels(count, glm::u8vec4(0));
    if (pixels == nullptr) return texels;
    const std::vector<float> v = unpackImage(pixels_.unpack, width, height, format, type, pixels);
    const auto n = std::size_t(pixelComponents(format));
    for (std::size_t k = 0; k < count; ++k) {
      const float* p = &v[k * n];
      glm::vec4 c;
      if (format == GL_COLOR_INDEX) {
        c = pixels_.maps.indexToRgba(shiftedIndex(transfer, std::int64_t(p[0])));
      } else {
        c = pixelToRgba(format, p) * transfer.scale + transfer.bias;
        if (transfer.mapColor) c = pixels_.maps.mapColor(c);
      }
      for (int q = 0; q < 4; ++q) {
        texels[k][q] =
            static_cast<unsigned char>(std::nearbyint(std::clamp(c[q], 0.0f, 1.0f) * 255.0f));
      }
    }
    return texels;
  }
  if (type == GL_UNSIGNED_BYTE || pixels == nullptr) {
    return unpackTexImage(width, height, format, pixels);
  }
  // Each component to 8 bits as Mesa's texstore converts it (format_utils.h): unsigned
  // integers by (x·255 + half) / max, signed ones likewise with negatives 0 (snorm to unorm),
  // floats clamped and rounded to even (_mesa_float_to_unorm); rows padded to the unpack
  // alignment. The bytes are then unpacked as GL_UNSIGNED_BYTE's. (An unsized internal format
  // with 16-bit pixels is stored at 16 bits by Mesa, at 8 here.)
  const int n = pixelComponents(format);
  std::size_t size = 1;
  switch (type) {
    case GL_BYTE:
      size = 1;
      break;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      size = 2;
      break;
    default:
      size = 4;
      break;
  }
  auto unorm = [](std::uint64_t x, int bits) {
    const std::uint64_t max = (std::uint64_t{1} << bits) - 1,
                        half = (std::uint64_t{1} << (bits - 1)) - 1;
    return static_cast<unsigned char>((x * 255u + half) / max);
  };
  auto snorm = [&](std::int64_t x, int bits) {
    return x <= 0 ? static_cast<unsigned char>(0) : unorm(static_cast<std::uint64_t>(x), bits - 1);
  };
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(n);
  // The source under every unpack mode but byte swapping (as the byte path); the bytes packed
  // tight (alignment 1, no skips) and read back as such.
  const ImageLayout layout = imageLayout(pixels_.unpack, width, n, static_cast<int>(size));
  const std::size_t stride = layout.rowBytes;
  const std::size_t byteStride = count;
  PixelStoreModes tight;
  tight.alignment = 1;
  std::vector<unsigned char> bytes(byteStride * static_cast<std::size_t>(height));
  const auto* src = static_cast<const unsigned char*>(pixels) + layout.first;
  for (GLsizei y = 0; y < height; ++y) {
    const unsigned char* row = src + static_cast<std::size_t>(y) * stride;
    for (std::size_t i = 0; i < count; ++i) {
      const unsigned char* c = row + i * size;
      unsigned char v = 0;
      switch (type) {
        case GL_BYTE:
          v = snorm(static_cast<signed char>(c[0]), 8);
          break;
        case GL_UNSIGNED_SHORT: {
          std::uint16_t u;
          std::memcpy(&u, c, 2);
          v = unorm(u, 16);
          break;
        }
        case GL_SHORT: {
          std::int16_t u;
          std::memcpy(&u, c, 2);
          v = snorm(u, 16);
          break;
        }
        case GL_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, c, 4);
          v = unorm(u, 32);
          break;
        }
        case GL_INT: {
          std::int32_t u;
          std::memcpy(&u, c, 4);
          v = snorm(u, 32);
          break;
        }
        default: {
          float u;
          std::memcpy(&u, c, 4);
          // NaN fails both tests and gives 0.
          v = u > 0.0f ? (u < 1.0f ? static_cast<unsigned char>(std::nearbyint(u * 255.0f)) : 255)
                       : 0;
          break;
        }
      }
      bytes[static_cast<std::size_t>(y) * byteStride + i] = v;
    }
  }
  return unpackTexImage(width, height, format, bytes.data(), &tight);
}

namespace {

bool isInternalFormat(GLint internalFormat) {
  switch (internalFormat) {
    case 1:
    case 2:
    case 3:
    case 4:
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
      return true;
    default:
      return false;
  }
}

bool isPixelType(GLenum type) {
  switch (type) {
    case GL_BITMAP:  // colour indices only (formatTypeError)
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return true;
    default:
      return false;
  }
}

// The error of a format and type pair for glTexImage/glTexSubImage (Mesa's
// _mesa_error_check_format_and_type): GL_INVALID_ENUM for a format or type pixels do not
// take, or GL_BITMAP with a format other than GL_COLOR_INDEX.
GLenum formatTypeError(GLenum format, GLenum type) {
  if (pixelComponents(format) == 0 || !isPixelType(type)) return GL_INVALID_ENUM;
  if (type == GL_BITMAP && format != GL_COLOR_INDEX) return GL_INVALID_ENUM;
  return GL_NO_ERROR;
}

// texture_formats_agree: every internal format here is a colour one, which takes colour and
// colour-index pixels (converted by the I_TO_* maps), not depth or stencil ones.
bool formatsAgree(GLenum format) {
  return format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX;
}

}  // namespace

GLenum Context::texImageError(const TexImage& m) {
  // Mesa's teximage(): the target, then texture_error_check's level, border, negative sizes,
  // format and type, internal format. All before any pixel is read or any memory allocated.
  const bool target1D = m.target == GL_TEXTURE_1D || m.target == GL_PROXY_TEXTURE_1D;
  const bool target2D = m.target == GL_TEXTURE_2D || m.target == GL_PROXY_TEXTURE_2D;
  if (!(m.dims == 1 ? target1D : target2D)) return GL_INVALID_ENUM;
  if (m.level < 0 || m.level >= kMaxTextureLevels) return GL_INVALID_VALUE;
  if (m.border != 0 && m.border != 1) return GL_INVALID_VALUE;
  if (m.width < 0 || m.height < 0) return GL_INVALID_VALUE;
  if (const GLenum e = formatTypeError(m.format, m.type); e != GL_NO_ERROR) return e;
  if (!isInternalFormat(m.internalFormat)) return GL_INVALID_VALUE;
  if (!formatsAgree(m.format)) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

bool Context::texImageSizeLegal(const TexImage& m) {
  // _mesa_legal_texture_dimensions (non-power-of-two sizes allowed, as Mesa's): each size less
  // twice the border in [0, max]; a 1D image's height is 1.
  const std::int64_t maxSize = kMaxTextureSize >> m.level, b = 2 * m.border;
  auto fits = [&](std::int64_t size) { return size >= b && size - b <= maxSize; };
  return fits(m.width) && (m.dims == 1 ? m.height == 1 : fits(m.height));
}

bool Context::texImageReadsPixels(const TexImage& m, const void* pixels) {
  // NULL pixels are zeros, made when the image is stored (texImage): nothing to read.
  if (pixels == nullptr) return false;
  if (texImageError(m) != GL_NO_ERROR || !texImageSizeLegal(m) || isProxy(m.target)) return false;
  // A list keeps the pixels whatever the filter will be when it is called (Mesa's save_TexImage
  // unpacks them too); run now, an image that will not fit reads none.
  return compilingList() || texImageFits(m);
}

// GL 2.1 table 3.15: the base internal format of an internal format (isInternalFormat's).
TextureFormat baseFormatOf(GLint internalFormat) {
  switch (internalFormat) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
      return TextureFormat::Alpha;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      return TextureFormat::Luminance;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      return TextureFormat::LuminanceAlpha;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      return TextureFormat::Intensity;
    case 3:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
      return TextureFormat::Rgb;
    default:
      return TextureFormat::Rgba;
  }
}

namespace {

// The bits per component (R, G, B, A; L and I in R) of the format llvmpipe stores an internal
// format in (Mesa's st_choose_format for llvmpipe, read back through GL_TEXTURE_*_SIZE: e.g.
// GL_RGBA4 and GL_RGBA2 B4G4R4A4, GL_RGB5_A1 B5G5R5A1, GL_R3_G3_B2 B2G3R3, GL_RGB4 B4G4R4X4,
// GL_RGB5 B5G5R5X1, GL_LUMINANCE4_ALPHA4 L4A4, GL_RGB10(_A2) R10G10B10(A2), the 12- and 16-bit
// ones 16 bits; GL_ALPHA4, GL_LUMINANCE4, GL_INTENSITY4 and GL_LUMINANCE6_ALPHA2 8 bits). 0:
// a component the base format lacks.
glm::ivec4 storedBits(GLint internalFormat) {
  switch (internalFormat) {
    case GL_RGBA2:
    case GL_RGBA4:
      return {4, 4, 4, 4};
    case GL_RGB5_A1:
      return {5, 5, 5, 1};
    case GL_R3_G3_B2:
      return {3, 3, 2, 0};
    case GL_RGB4:
      return {4, 4, 4, 0};
    case GL_RGB5:
      return {5, 5, 5, 0};
    case GL_LUMINANCE4_ALPHA4:
      return {4, 0, 0, 4};
    case GL_RGB10:
      return {10, 10, 10, 0};
    case GL_RGB10_A2:
      return {10, 10, 10, 2};
    case GL_RGB12:
    case GL_RGB16:
      return {16, 16, 16, 0};
    case GL_RGBA12:
    case GL_RGBA16:
      return {16, 16, 16, 16};
    case GL_ALPHA12:
    case GL_ALPHA16:
      return {0, 0, 0, 16};
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      return {16, 0, 0, 0};
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      return {16, 0, 0, 16};
    default:
      break;
  }
  switch (baseFormatOf(internalFormat)) {
    case TextureFormat::Alpha:
      return {0, 0, 0, 8};
    case TextureFormat::Luminance:
    case TextureFormat::Intensity:
      return {8, 0, 0, 0};
    case TextureFormat::LuminanceAlpha:
      return {8, 0, 0, 8};
    case TextureFormat::Rgb:
      return {8, 8, 8, 0};
    case TextureFormat::Rgba:
      break;
  }
  return {8, 8, 8, 8};
}

// Whether llvmpipe samples the format on its float path: a component wider than 8 bits
// (util_format_fits_8unorm fails: lp_bld_sample_soa.c rather than the 8-bit AoS path).
bool sampledInFloat(GLint internalFormat) {
  const glm::ivec4 b = storedBits(internalFormat);
  return b.r > 8 || b.g > 8 || b.b > 8 || b.a > 8;
}

// An 8-bit texel as the stored format keeps it, back in 8 bits: each component of fewer bits n
// rounded to n bits as Mesa's texstore does (_mesa_unorm_to_unorm: (x·(2^n − 1) + 127) / 255),
// then expanded to 8 bits by repeating its bits, as Mesa reads them back (measured: 5-bit 28 is
// 231, 3-bit 1 is 36); L and I in R, G and B (I in A too) as inFormat stores them.
glm::u8vec4 quantized(GLint internalFormat, glm::u8vec4 c) {
  const glm::ivec4 bits = storedBits(internalFormat);
  const TextureFormat f = baseFormatOf(internalFormat);
  auto q = [](unsigned x, int n) {
    if (n <= 0 || n >= 8) return static_cast<unsigned char>(x);
    const unsigned max = (1u << n) - 1u;
    const unsigned v = (x * max + 127u) / 255u;
    // The n bits repeated down to 8 (bit replication: 5 bits abcde to abcdeabc).
    unsigned r = 0;
    for (int shift = 8 - n; shift > -n; shift -= n) r |= shift >= 0 ? v << shift : v >> -shift;
    return static_cast<unsigned char>(r & 0xffu);
  };
  if (f == TextureFormat::Luminance || f == TextureFormat::LuminanceAlpha ||
      f == TextureFormat::Intensity) {
    const unsigned char l = q(c.r, bits.r);
    return {l, l, l, f == TextureFormat::Intensity ? l : q(c.a, bits.a)};
  }
  return {q(c.r, bits.r), q(c.g, bits.g), q(c.b, bits.b), q(c.a, bits.a)};
}

// An RGBA colour as a texture of base format f holds it (GL 2.1 §3.8.1: L and I take R; the
// components the format lacks read as 1 for alpha, and colour is unused in an alpha texture).
glm::vec4 inFormat(TextureFormat f, const glm::vec4& c) {
  switch (f) {
    case TextureFormat::Alpha:
      return {0.0f, 0.0f, 0.0f, c.a};
    case TextureFormat::Luminance:
      return {c.r, c.r, c.r, 1.0f};
    case TextureFormat::LuminanceAlpha:
      return {c.r, c.r, c.r, c.a};
    case TextureFormat::Intensity:
      return {c.r, c.r, c.r, c.r};
    case TextureFormat::Rgb:
      return {c.r, c.g, c.b, 1.0f};
    case TextureFormat::Rgba:
      break;
  }
  return c;
}

glm::u8vec4 inFormat(TextureFormat f, glm::u8vec4 c) {
  switch (f) {
    case TextureFormat::Alpha:
      return {255, 255, 255, c.a};
    case TextureFormat::Luminance:
      return {c.r, c.r, c.r, 255};
    case TextureFormat::LuminanceAlpha:
      return {c.r, c.r, c.r, c.a};
    case TextureFormat::Intensity:
      return {c.r, c.r, c.r, c.r};
    case TextureFormat::Rgb:
      return {c.r, c.g, c.b, 255};
    case TextureFormat::Rgba:
      break;
  }
  return c;
}

std::optional<TextureWrap> wrapOf(GLenum wrap) {
  if (wrap == GL_CLAMP)
    return TextureWrap::Clamp;  // not a scene file's: kTextureWrapNames lacks it
  return fromGl(kTextureWrapNames, wrap);
}

// Mesa's rounding of a float parameter that names an enum (_mesa_texture_parameterf).
GLint enumParam(GLfloat v) {
  return v > 0.0f ? static_cast<GLint>(v + 0.5f) : static_cast<GLint>(v - 0.5f);
}

}  // namespace

namespace {

// The bytes a texel takes in the format llvmpipe stores an internal format in (storedBits'
// components, padded as its formats are: RGB8 as R8G8B8X8, RGB16 as R16G16B16X16, RGB10 as
// R10G10B10X2, L4A4 in one byte).
std::uint64_t storedBytesPerTexel(GLint internalFormat) {
  const glm::ivec4 b = storedBits(internalFormat);
  const int bytes = (b.r + b.g + b.b + b.a + 7) / 8;
  return bytes <= 1 ? 1 : bytes <= 2 ? 2 : bytes <= 4 ? 4 : 8;
}

// llvmpipe_texture_layout's size of a resource width0 × height0 with levels 0 to lastLevel:
// each level's rows aligned to 4 texels (1D: one row) and 64 bytes, its image to 64 bytes;
// false once the running total passes kMaxTextureBytes (lp_texture.c's llvmpipe_texture_layout,
// llvmpipe_can_create_resource).
bool llvmpipeResourceFits(std::uint64_t bytesPerTexel, std::uint64_t width, std::uint64_t height,
                          bool oneDimensional, int lastLevel) {
  auto align = [](std::uint64_t v, std::uint64_t a) { return (v + a - 1) / a * a; };
  std::uint64_t total = 0;
  for (int k = 0; k <= lastLevel; ++k) {
    const std::uint64_t rowBytes = align(align(width, 4) * bytesPerTexel, 64);
    const std::uint64_t rows = oneDimensional ? height : align(height, 4);
    total += align(rowBytes * rows, 64);
    if (total > kMaxTextureBytes) return false;
    width = std::max<std::uint64_t>(width / 2, 1);
    height = std::max<std::uint64_t>(height / 2, 1);
  }
  return true;
}

}  // namespace

bool Context::texImageFits(const TexImage& m) {
  if (m.width <= 0 || m.height <= 0) return true;  // st_TestProxyTexImage: empty ones always fit
  const TextureObject* t = boundTextureObject(m.target);
  const bool oneLevel = m.level == 0 && t != nullptr && !isProxy(m.target) &&
                        (t->minFilter == GL_NEAREST || t->minFilter == GL_LINEAR);
  // Otherwise "a full set of mipmaps": util_logbase2 of the larger size, from this size down.
  const auto larger = static_cast<std::uint32_t>(std::max(m.width, m.height));
  const int lastLevel = oneLevel ? 0 : std::bit_width(larger) - 1;
  return llvmpipeResourceFits(storedBytesPerTexel(m.internalFormat),
                              static_cast<std::uint64_t>(m.width),
                              static_cast<std::uint64_t>(m.height), m.dims == 1, lastLevel);
}

void Context::texImage(const TexImage& image) {
  // A list's image, replayed: its texels are copied only for an image that is stored (one
  // rejected costs no allocation).
  TexImage copy{image.target, image.level,  image.internalFormat, image.width, image.height,
                image.border, image.format, image.type,           {},          image.dims};
  if (texImageError(copy) == GL_NO_ERROR && texImageSizeLegal(copy) && !isProxy(copy.target) &&
      texImageFits(copy)) {
    copy.texels = image.texels;
  }
  texImage(std::move(copy));
}

void Context::texImage(TexImage&& image) {
  if (refuses()) return;
  if (const GLenum e = texImageError(image); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  const bool proxy = isProxy(image.target);
  const bool legal = texImageSizeLegal(image);
  if (reject(!legal && !proxy, GL_INVALID_VALUE)) return;
  // Mesa's teximage: the size against the driver's storage before anything is stored
  // (GL_OUT_OF_MEMORY for a real target, "image too large").
  const bool fits = legal && texImageFits(image);
  if (reject(!fits && !proxy, GL_OUT_OF_MEMORY)) return;
  TextureObject& t = *boundTextureObject(image.target);
  const auto k = static_cast<std::size_t>(image.level);
  if (proxy) {
    // A proxy holds the image's state only, cleared when it would not fit (GL 2.1 §3.8.1); its
    // border is kept (Mesa strips borders only from images it stores).
    if (t.levels.size() <= k) t.levels.resize(k + 1);
    t.levels[k] =
        fits ? TextureImage{image.width, image.height, image.internalFormat, {}, image.border}
             : TextureImage{};
    return;
  }
  // The new image is made whole before the texture changes: an allocation that fails on the
  // way (std::bad_alloc, GL_OUT_OF_MEMORY at the entry point) leaves the texture as it was.
  TextureImage level;
  // A border is stripped, as Mesa's gallium drivers do (teximage's strip_texture_border): the
  // image is the inner (width − 2) × (height − 2) texels, GL_TEXTURE_BORDER 0, and GL_CLAMP
  // samples the border colour (llvmpipe has no border texels). A 2-wide image so becomes empty.
  const int b = image.border;
  level.width = image.width - 2 * b;
  level.height = image.dims == 1 ? 1 : image.height - 2 * b;
  if (level.width == 0 || level.height == 0) level.width = level.height = 0;
  level.internalFormat = image.internalFormat;
  level.border = 0;
  // NULL pixels (no texels read): an image of zeros, as unpackTexImage makes them.
  const std::size_t count =
      std::size_t(image.width) * std::size_t(image.dims == 1 ? 1 : image.height);
  if (image.texels.size() != count) image.texels.assign(count, glm::u8vec4(0));
  if (b == 0) {
    level.texels = std::move(image.texels);
  } else {
    level.texels.assign(static_cast<std::size_t>(level.width) * std::size_t(level.height),
                        glm::u8vec4(0));
    const int rowOffset = image.dims == 1 ? 0 : b;
    for (int j = 0; j < level.height; ++j) {
      for (int i = 0; i < level.width; ++i) {
        const std::size_t from =
            std::size_t(j + rowOffset) * std::size_t(image.width) + std::size_t(i + b);
        if (from < image.texels.size()) {
          level.texels[std::size_t(j) * std::size_t(level.width) + std::size_t(i)] =
              image.texels[from];
        }
      }
    }
  }
  const TextureFormat base = baseFormatOf(image.internalFormat);
  for (glm::u8vec4& c : level.texels) c = quantized(image.internalFormat, inFormat(base, c));
  if (t.levels.size() <= k) t.levels.resize(k + 1);
  t.levels[k] = std::move(level);
  t.dirty = true;
}

GLenum Context::texSubImageError(const TexSubImage& m) {
  if (m.target != (m.dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D)) return GL_INVALID_ENUM;
  if (m.level < 0 || m.level >= kMaxTextureLevels) return GL_INVALID_VALUE;
  if (m.width < 0 || m.height < 0) return GL_INVALID_VALUE;
  if (const GLenum e = formatTypeError(m.format, m.type); e != GL_NO_ERROR) return e;
  if (!formatsAgree(m.format)) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

namespace {

// The error of a sub-image region of `level` (Mesa's subtexture_error_check order: the image
// defined, then the region inside it).
GLenum regionError(const TextureObject& t, GLint level, GLint x, GLint y, GLsizei w, GLsizei h) {
  const auto k = static_cast<std::size_t>(level);
  if (k >= t.levels.size() || t.levels[k].width == 0) return GL_INVALID_OPERATION;
  const TextureImage& l = t.levels[k];
  if (x < 0 || y < 0 || std::int64_t{x} + w > l.width || std::int64_t{y} + h > l.height) {
    return GL_INVALID_VALUE;
  }
  return GL_NO_ERROR;
}

}  // namespace

void Context::texSubImage(const TexSubImage& m) {
  if (refuses()) return;
  if (const GLenum e = texSubImageError(m); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  TextureObject& t = *boundTextureObject(m.target);
  if (const GLenum e = regionError(t, m.level, m.x, m.y, m.width, m.height); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  TextureImage& l = t.levels[static_cast<std::size_t>(m.level)];
  const TextureFormat base = baseFormatOf(l.internalFormat);
  for (GLsizei j = 0; j < m.height; ++j) {
    for (GLsizei i = 0; i < m.width; ++i) {
      const std::size_t from = static_cast<std::size_t>(j) * static_cast<std::size_t>(m.width) +
                               static_cast<std::size_t>(i);
      const std::size_t to = static_cast<std::size_t>(m.y + j) * static_cast<std::size_t>(l.width) +
                             static_cast<std::size_t>(m.x + i);
      if (from < m.texels.size()) {
        l.texels[to] = quantized(l.internalFormat, inFormat(base, m.texels[from]));
      }
    }
  }
  t.dirty = true;
}

namespace {

// The framebuffer's RGBA8 pixels of a rectangle (bottom row first), zero outside it.
std::vector<glm::u8vec4> readRect(const raster::Framebuffer* fb, GLint x, GLint y, GLsizei w,
                                  GLsizei h) {
  std::vector<glm::u8vec4> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h),
                               glm::u8vec4(0));
  if (fb == nullptr) return out;
  for (GLsizei j = 0; j < h; ++j) {
    const std::int64_t fy = std::int64_t{y} + j;
    if (fy < 0 || fy >= fb->height) continue;
    for (GLsizei i = 0; i < w; ++i) {
      const std::int64_t fx = std::int64_t{x} + i;
      if (fx < 0 || fx >= fb->width) continue;
      out[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] =
          fb->color[static_cast<std::size_t>(fy) * static_cast<std::size_t>(fb->width) +
                    static_cast<std::size_t>(fx)];
    }
  }
  return out;
}

}  // namespace

void Context::copyTexImage(GLenum target, GLint level, GLint internalFormat, GLint x, GLint y,
                           GLsizei width, GLsizei height, GLint border, int dims) {
  if (refuses()) return;
  TexImage image{target, level,   internalFormat,   width, height,
                 border, GL_RGBA, GL_UNSIGNED_BYTE, {},    dims};
  if (isProxy(target)) {
    error(GL_INVALID_ENUM);
    return;
  }
  if (const GLenum e = texImageError(image); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  if (reject(!texImageSizeLegal(image), GL_INVALID_VALUE)) return;
  if (reject(!texImageFits(image), GL_OUT_OF_MEMORY)) return;
  image.texels = readRect(framebuffer(), x, y, width, height);
  texImage(std::move(image));
}

void Context::copyTexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                              GLint y, GLsizei width, GLsizei height, int dims) {
  if (refuses()) return;
  TexSubImage m{target, level,   xoffset,          yoffset, width,
                height, GL_RGBA, GL_UNSIGNED_BYTE, {},      dims};
  if (const GLenum e = texSubImageError(m); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  if (const GLenum e =
          regionError(*boundTextureObject(target), level, xoffset, yoffset, width, height);
      e != GL_NO_ERROR) {
    error(e);
    return;
  }
  // Only the part inside the framebuffer is copied (Mesa's _mesa_clip_copytexsubimage): the
  // texels of the rest stay as they were.
  const raster::Framebuffer* fb = framebuffer();
  if (fb == nullptr) return;
  const GLint x0 = std::max(x, 0), y0 = std::max(y, 0);
  const auto x1 = static_cast<GLint>(std::min<std::int64_t>(std::int64_t{x} + width, fb->width));
  const auto y1 = static_cast<GLint>(std::min<std::int64_t>(std::int64_t{y} + height, fb->height));
  if (x1 <= x0 || y1 <= y0) return;
  m.x = xoffset + (x0 - x);
  m.y = yoffset + (y0 - y);
  m.width = x1 - x0;
  m.height = y1 - y0;
  m.texels = readRect(fb, x0, y0, m.width, m.height);
  texSubImage(m);
}

void Context::texParameter(GLenum target, GLenum pname, const std::array<GLfloat, 4>& value,
                           bool vector) {
  if (refuses(!isTextureTarget(target))) return;
  TextureObject& t = *boundTextureObject(target);
  const auto v = static_cast<GLenum>(enumParam(value[0]));
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (reject(v != GL_NEAREST && v != GL_LINEAR && v != GL_NEAREST_MIPMAP_NEAREST &&
                     v != GL_LINEAR_MIPMAP_NEAREST && v != GL_NEAREST_MIPMAP_LINEAR &&
                     v != GL_LINEAR_MIPMAP_LINEAR,
                 GL_INVALID_ENUM))
        return;
      t.minFilter = v;
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (reject(v != GL_NEAREST && v != GL_LINEAR, GL_INVALID_ENUM)) return;
      t.magFilter = v;
      break;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
      if (reject(v != GL_REPEAT && v != GL_CLAMP && v != GL_CLAMP_TO_EDGE, GL_INVALID_ENUM)) return;
      (pname == GL_TEXTURE_WRAP_S ? t.wrapS : t.wrapT) = v;
      break;
    case GL_TEXTURE_BORDER_COLOR:
      // A vector parameter: glTexParameterf/i name it with GL_INVALID_ENUM (as Mesa).
      if (reject(!vector, GL_INVALID_ENUM)) return;
      t.borderColor = glm::clamp(glm::vec4(value[0], value[1], value[2], value[3]), 0.0f, 1.0f);
      break;
    case GL_TEXTURE_PRIORITY:
      t.priority = std::clamp(value[0], 0.0f, 1.0f);
      return;  // nothing sampled changes
    default:
      error(GL_INVALID_ENUM);
      return;
  }
  t.dirty = true;
}

void Context::texEnv(GLenum target, GLenum pname, const std::array<GLfloat, 4>& value) {
  if (refuses()) return;
  if (reject(target != GL_TEXTURE_ENV, GL_INVALID_ENUM)) return;
  if (pname == GL_TEXTURE_ENV_COLOR) {
    texturing_.envColor = glm::clamp(glm::vec4(value[0], value[1], value[2], value[3]), 0.0f, 1.0f);
    return;
  }
  const auto v = static_cast<GLenum>(static_cast<GLint>(value[0]));
  if (reject(pname != GL_TEXTURE_ENV_MODE || (v != GL_MODULATE && v != GL_REPLACE &&
                                              v != GL_DECAL && v != GL_BLEND && v != GL_ADD),
             GL_INVALID_ENUM))
    return;
  texturing_.envMode = v;
}

TexEnvMode Context::texEnvMode() const {
  switch (texturing_.envMode) {
    case GL_BLEND:
      return TexEnvMode::Blend;
    case GL_ADD:
      return TexEnvMode::Add;
    default:
      return fromGl(kTexEnvNames, texturing_.envMode).value_or(TexEnvMode::Modulate);
  }
}

std::shared_ptr<const Texture> Context::sampledTexture() {
  // Mesa's update_single_texture_unit_state: the first enabled target, 2D before 1D, whose
  // texture is complete (an incomplete 2D texture gives way to a complete 1D one).
  std::shared_ptr<const Texture> sampled;
  if (texturing_.enabled2D) sampled = sampledTexture(*boundTextureObject(GL_TEXTURE_2D), false);
  if (!sampled && texturing_.enabled1D) {
    sampled = sampledTexture(*boundTextureObject(GL_TEXTURE_1D), true);
  }
  return sampled;
}

std::shared_ptr<const Texture> Context::sampledTexture(TextureObject& t, bool oneDimensional) {
  if (!t.dirty) return t.sampled;
  // An allocation that fails (a copy of a large image: GL_OUT_OF_MEMORY from the draw) leaves
  // the texture to be made on the next draw, not silently untextured from then on.
  try {
    return makeSampledTexture(t, oneDimensional);
  } catch (...) {
    t.sampled.reset();
    t.dirty = true;
    throw;
  }
}

std::shared_ptr<const Texture> Context::makeSampledTexture(TextureObject& t, bool oneDimensional) {
  t.dirty = false;
  t.sampled.reset();
  if (t.levels.empty() || t.levels[0].width <= 0 || t.levels[0].height <= 0) return nullptr;
  const TextureImage& base = t.levels[0];
  const bool mipmapped = t.minFilter != GL_NEAREST && t.minFilter != GL_LINEAR;
  int levels = 1;
  if (mipmapped) {
    // GL 2.1 §3.8.10: a mipmapping filter needs every level down to 1×1, each half the last
    // (rounded down, at least 1) in the base level's internal format; else the texture is
    // incomplete and texturing is as if disabled.
    for (int size = std::max(base.width, base.height); size > 1; size /= 2) ++levels;
    for (int k = 1; k < levels; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (kk >= t.levels.size()) return nullptr;
      const TextureImage& l = t.levels[kk];
      if (l.width != std::max(1, base.width >> k) || l.height != std::max(1, base.height >> k) ||
          l.internalFormat != base.internalFormat)
        return nullptr;
    }
  }
  auto tex = std::make_shared<Texture>();
  tex->width = base.width;
  tex->height = base.height;
  tex->texels = base.texels;
  tex->format = baseFormatOf(base.internalFormat);
  tex->floatPath = sampledInFloat(base.internalFormat);
  tex->filter = t.magFilter == GL_NEAREST ? TextureFilter::Nearest : TextureFilter::Linear;
  const bool minNearest = t.minFilter == GL_NEAREST || t.minFilter == GL_NEAREST_MIPMAP_NEAREST ||
                          t.minFilter == GL_NEAREST_MIPMAP_LINEAR;
  const TextureFilter minFilter = minNearest ? TextureFilter::Nearest : TextureFilter::Linear;
  if (minFilter != tex->filter) tex->minFilter = minFilter;
  if (mipmapped) {
    tex->mipmap =
        t.minFilter == GL_NEAREST_MIPMAP_NEAREST || t.minFilter == GL_LINEAR_MIPMAP_NEAREST
            ? MipmapFilter::Nearest
            : MipmapFilter::Linear;
    for (int k = 1; k < levels; ++k) {
      const TextureImage& l = t.levels[static_cast<std::size_t>(k)];
      tex->mipmaps.push_back({l.width, l.height, l.texels});
    }
  }
  tex->wrapS = wrapOf(t.wrapS).value_or(TextureWrap::Repeat);
  // A 1D texture has no t: its one row samples as if repeated.
  tex->wrapT = oneDimensional ? TextureWrap::Repeat : wrapOf(t.wrapT).value_or(TextureWrap::Repeat);
  tex->oneDimensional = oneDimensional;
  tex->border = inFormat(tex->format, t.borderColor);
  t.sampled = std::move(tex);
  return t.sampled;
}

void Context::texGen(GLenum coord, GLenum pname, const std::array<GLdouble, 4>& value) {
  if (refuses(coord < GL_S || coord > GL_Q)) return;
  TexGenCoord& g = texturing_.gen[coord - GL_S];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const auto mode = static_cast<GLenum>(static_cast<GLint>(value[0]));
      // GL 2.1 §2.11.4: SPHERE_MAP generates s and t only.
      if (reject(mode != GL_OBJECT_LINEAR && mode != GL_EYE_LINEAR &&
                     (mode != GL_SPHERE_MAP || coord == GL_R || coord == GL_Q),
                 GL_INVALID_ENUM))
        return;
      g.mode = mode;
      return;
    }
    case GL_OBJECT_PLANE:
      // A scalar form sets the plane (param, 0, 0, 0), as Mesa's _mesa_TexGenf.
      g.objectPlane = {value[0], value[1], value[2], value[3]};
      return;
    case GL_EYE_PLANE: {
      // Kept as p · M⁻¹ of the modelview at this call (GL 2.1 eq. 2.15), in float as Mesa.
      const glm::vec4 p(static_cast<float>(value[0]), static_cast<float>(value[1]),
                        static_cast<float>(value[2]), static_cast<float>(value[3]));
      g.eyePlane = glm::dvec4(p * glm::inverse(modelview()));
      return;
    }
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

glm::vec4 Context::generatedTexcoord(const glm::vec4& pObject, const glm::vec4& pEye,
                                     const glm::vec3& nEye) const {
  glm::vec4 tc = current_.texcoord;
  // Sphere map (GL 2.1 eq. 2.16–2.18): the eye direction u, reflected about the normal.
  glm::vec2 sphere(0.0f);
  if ((texturing_.gen[0].enabled && texturing_.gen[0].mode == GL_SPHERE_MAP) ||
      (texturing_.gen[1].enabled && texturing_.gen[1].mode == GL_SPHERE_MAP)) {
    const glm::vec3 p(pEye);
    const float len = glm::length(p);
    const glm::vec3 u = len > 0.0f ? p / len : p;
    const glm::vec3 r = u - 2.0f * nEye * glm::dot(nEye, u);
    const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
    sphere = m > 0.0f ? glm::vec2(r.x / m + 0.5f, r.y / m + 0.5f) : glm::vec2(0.5f);
  }
  for (int k = 0; k < 4; ++k) {
    const TexGenCoord& g = texturing_.gen[static_cast<std::size_t>(k)];
    if (!g.enabled) continue;
    switch (g.mode) {
      case GL_OBJECT_LINEAR:
        tc[k] = glm::dot(glm::vec4(g.objectPlane), pObject);
        break;
      case GL_EYE_LINEAR:
        tc[k] = glm::dot(glm::vec4(g.eyePlane), pEye);
        break;
      default:
        tc[k] = sphere[k];
        break;
    }
  }
  return tc;
}

namespace {

TexQuery enumAnswer(GLenum v) {
  TexQuery q;
  q.v[0] = static_cast<double>(v);
  return q;
}

TexQuery colorAnswer(const glm::vec4& c) {
  TexQuery q;
  q.n = 4;
  q.color = true;
  for (int k = 0; k < 4; ++k) q.v[k] = static_cast<double>(c[k]);
  return q;
}

}  // namespace

std::optional<TexQuery> Context::getTexParameter(GLenum target, GLenum pname) {
  if (refuses(!isTextureTarget(target))) return std::nullopt;
  const TextureObject& t = *boundTextureObject(target);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      return enumAnswer(t.minFilter);
    case GL_TEXTURE_MAG_FILTER:
      return enumAnswer(t.magFilter);
    case GL_TEXTURE_WRAP_S:
      return enumAnswer(t.wrapS);
    case GL_TEXTURE_WRAP_T:
      return enumAnswer(t.wrapT);
    case GL_TEXTURE_BORDER_COLOR:
      return colorAnswer(t.borderColor);
    case GL_TEXTURE_PRIORITY: {
      TexQuery q;
      q.v[0] = static_cast<double>(t.priority);
      q.color = true;  // Mesa's FLOAT_TO_INT for the integer form
      return q;
    }
    case GL_TEXTURE_RESIDENT:
      return enumAnswer(GL_TRUE);
    default:
      error(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

std::optional<TexQuery> Context::getTexLevelParameter(GLenum target, GLint level, GLenum pname) {
  if (refuses(!isTextureTarget(target) && !isProxy(target))) return std::nullopt;
  if (reject(level < 0 || level >= kMaxTextureLevels, GL_INVALID_VALUE)) return std::nullopt;
  const TextureObject& t = *boundTextureObject(target);
  const auto k = static_cast<std::size_t>(level);
  const TextureImage none;
  const TextureImage& l = k < t.levels.size() ? t.levels[k] : none;
  const bool defined = l.width > 0;
  // Mesa's get_tex_level_parameter_image: an undefined image answers 0, its internal format
  // GL_RGBA.
  const TextureFormat base = baseFormatOf(l.internalFormat);
  // The stored format's bits (storedBits), as Mesa answers for llvmpipe's choice.
  const glm::ivec4 stored = storedBits(l.internalFormat);
  auto bits = [&](bool has, int n) { return enumAnswer(defined && has ? GLenum(n) : 0); };
  const bool color = base == TextureFormat::Rgb || base == TextureFormat::Rgba;
  const bool alpha = base == TextureFormat::Alpha || base == TextureFormat::LuminanceAlpha ||
                     base == TextureFormat::Rgba;
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      return enumAnswer(static_cast<GLenum>(l.width));
    case GL_TEXTURE_HEIGHT:
      return enumAnswer(static_cast<GLenum>(l.height));
    case GL_TEXTURE_BORDER:
      return enumAnswer(static_cast<GLenum>(l.border));
    case GL_TEXTURE_INTERNAL_FORMAT:
      return enumAnswer(defined ? static_cast<GLenum>(l.internalFormat) : GL_RGBA);
    case GL_TEXTURE_RED_SIZE:
      return bits(color, stored.r);
    case GL_TEXTURE_GREEN_SIZE:
      return bits(color, stored.g);
    case GL_TEXTURE_BLUE_SIZE:
      return bits(color, stored.b);
    case GL_TEXTURE_ALPHA_SIZE:
      return bits(alpha, stored.a);
    case GL_TEXTURE_LUMINANCE_SIZE:
      return bits(base == TextureFormat::Luminance || base == TextureFormat::LuminanceAlpha,
                  stored.r);
    case GL_TEXTURE_INTENSITY_SIZE:
      return bits(base == TextureFormat::Intensity, stored.r);
    default:
      error(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

std::optional<TexQuery> Context::getTexEnv(GLenum target, GLenum pname) {
  if (refuses(target != GL_TEXTURE_ENV)) return std::nullopt;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      return enumAnswer(texturing_.envMode);
    case GL_TEXTURE_ENV_COLOR:
      return colorAnswer(texturing_.envColor);
    default:
      error(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

std::optional<TexQuery> Context::getTexGen(GLenum coord, GLenum pname) {
  if (refuses(coord < GL_S || coord > GL_Q)) return std::nullopt;
  const TexGenCoord& g = texturing_.gen[coord - GL_S];
  TexQuery q;
  switch (pname) {
    case GL_TEXTURE_GEN_MODE:
      return enumAnswer(g.mode);
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE: {
      const glm::dvec4& p = pname == GL_OBJECT_PLANE ? g.objectPlane : g.eyePlane;
      q.n = 4;
      for (int k = 0; k < 4; ++k) q.v[k] = p[k];
      return q;
    }
    default:
      error(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

void Context::prioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities) {
  if (refuses(n < 0, GL_INVALID_VALUE)) return;
  if (names == nullptr || priorities == nullptr) return;
  for (GLsizei k = 0; k < n; ++k) {
    if (names[k] == 0) continue;
    const auto it = shared_->textures.find(names[k]);
    if (it != shared_->textures.end()) it->second.priority = std::clamp(priorities[k], 0.0f, 1.0f);
  }
}

GLboolean Context::areTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences) {
  if (refuses(n < 0, GL_INVALID_VALUE)) return GL_FALSE;
  if (names == nullptr || residences == nullptr) return GL_FALSE;
  for (GLsizei k = 0; k < n; ++k) {
    if (reject(names[k] == 0 || shared_->textures.count(names[k]) == 0, GL_INVALID_VALUE)) {
      return GL_FALSE;
    }
  }
  return GL_TRUE;  // all resident: Mesa leaves `residences` as it is
}

}  // namespace lightlab::gl
