// Texture objects (GL 2.1 §3.8): names, binding, glTexImage2D's unpacking into RGBA8, filter and
// wrap parameters, the texture environment, and the raster::Texture the pipeline samples once the
// bound texture is complete.
#include "lightlab/gl/context.h"

#include <algorithm>
#include <optional>

#include <glm/common.hpp>

namespace lightlab::gl {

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
    if (texturing_.bound == names[k]) texturing_.bound = 0;  // GL 2.1 §3.8.12: reverts to 0
  }
}

void Context::bindTexture(GLenum target, GLuint name) {
  if (refuses(target != GL_TEXTURE_2D)) return;
  shared_->textures[name].bound = true;
  texturing_.bound = name;
}

bool Context::isTexture(GLuint name) const {
  auto it = shared_->textures.find(name);
  return name != 0 && it != shared_->textures.end() && it->second.bound;
}

TextureObject* Context::boundTextureObject() {
  return &shared_->textures[texturing_.bound];
}

std::vector<glm::u8vec4> Context::unpackTexImage(GLsizei width, GLsizei height, GLenum format,
                                                 const void* pixels) const {
  const int n = formatComponents(format);
  std::vector<glm::u8vec4> texels(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::u8vec4(0));
  if (pixels == nullptr) return texels;
  const std::size_t stride = rowStride(width, n, client_.unpackAlignment);
  const auto* src = static_cast<const unsigned char*>(pixels);
  for (GLsizei y = 0; y < height; ++y) {
    const unsigned char* row = src + static_cast<std::size_t>(y) * stride;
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
        default:
          break;
      }
      texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
             static_cast<std::size_t>(x)] = t;
    }
  }
  return texels;
}

namespace {

bool isInternalFormat(GLint internalFormat) {
  switch (internalFormat) {
    case 1:
    case 2:
    case 3:
    case 4:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:
    case GL_INTENSITY:
    case GL_RGB:
    case GL_RGBA:
    case GL_RGB8:
    case GL_RGBA8:
    case GL_RGB5:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_LUMINANCE8:
    case GL_ALPHA8:
    case GL_LUMINANCE8_ALPHA8:
      return true;
    default:
      return false;
  }
}

}  // namespace

GLenum Context::texImageError(const TexImage& m) {
  // Mesa's teximage(): the target, then texture_error_check's level, border, negative sizes,
  // format and type, internal format; then _mesa_legal_texture_dimensions. All before any
  // pixel is read or any memory allocated.
  if (m.target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
  if (m.level < 0 || m.level >= kMaxTextureLevels) return GL_INVALID_VALUE;
  if (m.border != 0) return GL_INVALID_VALUE;
  if (m.width < 0 || m.height < 0) return GL_INVALID_VALUE;
  if (formatComponents(m.format) == 0 || m.type != GL_UNSIGNED_BYTE) return GL_INVALID_ENUM;
  if (!isInternalFormat(m.internalFormat)) return GL_INVALID_VALUE;
  const int maxSize = kMaxTextureSize >> m.level;
  if (m.width > maxSize || m.height > maxSize) return GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

namespace {

// GL 2.1 table 3.15: the base internal format of an internal format (isInternalFormat's).
TextureFormat baseFormatOf(GLint internalFormat) {
  switch (internalFormat) {
    case GL_ALPHA:
    case GL_ALPHA8:
      return TextureFormat::Alpha;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE8:
      return TextureFormat::Luminance;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE8_ALPHA8:
      return TextureFormat::LuminanceAlpha;
    case GL_INTENSITY:
      return TextureFormat::Intensity;
    case 3:
    case GL_RGB:
    case GL_RGB8:
    case GL_RGB5:
      return TextureFormat::Rgb;
    default:
      return TextureFormat::Rgba;
  }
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

void Context::texImage2D(const TexImage& image) {
  if (refuses()) return;
  if (const GLenum e = texImageError(image); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  TextureObject& t = *boundTextureObject();
  if (t.levels.size() <= static_cast<std::size_t>(image.level)) {
    t.levels.resize(static_cast<std::size_t>(image.level) + 1);
  }
  TextureImage& level = t.levels[static_cast<std::size_t>(image.level)];
  level.width = image.width;
  level.height = image.height;
  level.internalFormat = image.internalFormat;
  level.texels = image.texels;
  const TextureFormat base = baseFormatOf(image.internalFormat);
  for (glm::u8vec4& c : level.texels) c = inFormat(base, c);
  t.dirty = true;
}

void Context::texParameter(GLenum target, GLenum pname, const std::array<GLfloat, 4>& value,
                           bool vector) {
  if (refuses(target != GL_TEXTURE_2D)) return;
  TextureObject& t = *boundTextureObject();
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
  TextureObject& t = *boundTextureObject();
  if (!t.dirty) return t.sampled;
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
  tex->wrapT = wrapOf(t.wrapT).value_or(TextureWrap::Repeat);
  tex->border = inFormat(tex->format, t.borderColor);
  t.sampled = std::move(tex);
  return t.sampled;
}

}  // namespace lightlab::gl
