// Texture objects (GL 2.1 §3.8): names, binding, glTexImage2D's unpacking into RGBA8, filter and
// wrap parameters, the texture environment, and the raster::Texture the pipeline samples once the
// bound texture is complete.
#include "lightlab/gl/context.h"

#include <algorithm>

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
  // Under every unpack mode (GL 2.1 §3.6.4); one byte a component, so no byte swapping.
  const ImageLayout layout = imageLayout(pixels_.unpack, width, n, 1);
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

void Context::texImage2D(const TexImage& image) {
  if (refuses()) return;
  if (const GLenum e = texImageError(image); e != GL_NO_ERROR) {
    error(e);
    return;
  }
  TextureObject& t = *boundTextureObject();
  t.levelsGiven |= 1u << image.level;
  t.dirty = true;
  // Only level 0 is sampled; the others count for mipmap completeness only.
  if (image.level != 0) return;
  t.width = image.width;
  t.height = image.height;
  t.texels = image.texels;
}

void Context::texParameter(GLenum target, GLenum pname, GLint value) {
  if (refuses(target != GL_TEXTURE_2D)) return;
  TextureObject& t = *boundTextureObject();
  const auto v = static_cast<GLenum>(value);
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
    default:
      error(GL_INVALID_ENUM);
      return;
  }
  t.dirty = true;
}

void Context::texEnv(GLenum target, GLenum pname, GLint value) {
  if (refuses()) return;
  const auto v = static_cast<GLenum>(value);
  if (reject(target != GL_TEXTURE_ENV || pname != GL_TEXTURE_ENV_MODE ||
                 (v != GL_MODULATE && v != GL_REPLACE && v != GL_DECAL),
             GL_INVALID_ENUM))
    return;
  texturing_.envMode = v;
}

std::shared_ptr<const Texture> Context::sampledTexture() {
  TextureObject& t = *boundTextureObject();
  if (t.dirty) {
    t.dirty = false;
    t.sampled.reset();
    bool complete = t.width > 0 && t.height > 0;
    if (complete && t.minFilter != GL_NEAREST && t.minFilter != GL_LINEAR) {
      // GL 2.1 §3.8.10: a mipmapping filter needs every level down to 1×1, else the texture is
      // incomplete and texturing is as if disabled.
      int levels = 1;
      for (int size = std::max(t.width, t.height); size > 1; size /= 2) ++levels;
      const std::uint32_t all = (levels >= 32 ? ~0u : (1u << levels) - 1u);
      complete = (t.levelsGiven & all) == all;
    }
    if (complete) {
      auto tex = std::make_shared<Texture>();
      tex->width = t.width;
      tex->height = t.height;
      tex->texels = t.texels;
      // One filter for both directions: the magnification filter's.
      // GL_CLAMP samples as GL_CLAMP_TO_EDGE (no border texels).
      tex->filter = fromGl(kTextureFilterNames, t.magFilter).value_or(TextureFilter::Linear);
      tex->wrapS = fromGl(kTextureWrapNames, t.wrapS).value_or(TextureWrap::ClampToEdge);
      tex->wrapT = fromGl(kTextureWrapNames, t.wrapT).value_or(TextureWrap::ClampToEdge);
      t.sampled = std::move(tex);
    }
  }
  return t.sampled;
}

}  // namespace lightlab::gl
