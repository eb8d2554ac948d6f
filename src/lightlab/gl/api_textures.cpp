// The texture entry points (GL 2.1 §3.8, §2.11.4): names, binding, images (1D, 2D, proxies,
// sub-images, copies), parameters, the texture environment, texgen, priorities and residency,
// and their queries (api.cpp says how every entry point converts and forwards to the current
// Context).
#include <GL/gl.h>

#include <array>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

// A parameter vector as floats: a colour's four components (`color`; integers by GL 2.1
// table 2.9, as Mesa's INT_TO_FLOAT) or one value.
std::array<GLfloat, 4> vectorParam(bool color, const GLfloat* p) {
  if (color) return {p[0], p[1], p[2], p[3]};
  return {p[0], 0.0f, 0.0f, 0.0f};
}
std::array<GLfloat, 4> vectorParam(bool color, const GLint* p) {
  if (color) return {intToFloat(p[0]), intToFloat(p[1]), intToFloat(p[2]), intToFloat(p[3])};
  return {static_cast<GLfloat>(p[0]), 0.0f, 0.0f, 0.0f};
}

// glTexGen's vector: a plane's four values, or the mode's one.
template <class T>
std::array<GLdouble, 4> planeParam(GLenum pname, const T* p) {
  if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) {
    return {static_cast<GLdouble>(p[0]), static_cast<GLdouble>(p[1]), static_cast<GLdouble>(p[2]),
            static_cast<GLdouble>(p[3])};
  }
  return {static_cast<GLdouble>(p[0]), 0.0, 0.0, 0.0};
}

// A texture query's values into the caller's array: floats and doubles as they are, integers
// by Mesa's FLOAT_TO_INT for colours and truncation otherwise.
template <class T>
void answer(const std::optional<lightlab::gl::TexQuery>& q, T* out) {
  if (!q || out == nullptr) return;
  for (int k = 0; k < q->n; ++k) {
    if constexpr (std::is_same_v<T, GLint>) {
      out[k] = q->color ? floatToInt(q->v[k]) : static_cast<GLint>(q->v[k]);
    } else {
      out[k] = static_cast<T>(q->v[k]);
    }
  }
}

}  // namespace

extern "C" {

void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  guarded([&](Context& c) { c.genTextures(n, textures); });
}
void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  guarded([&](Context& c) { c.deleteTextures(n, textures); });
}
GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  return guarded(GLboolean{GL_FALSE}, [&](Context& c) -> GLboolean {
    return c.isTexture(texture) ? GL_TRUE : GL_FALSE;
  });
}
void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  record([=](Context& c) { c.bindTexture(target, texture); });
}
// glTexImage1D/2D: the pixels unpacked now, under the unpack state in force (GL 2.1 §5.4: lists
// keep the pixel values), and only once the arguments are valid and the image fits: a call GL
// rejects allocates nothing, and its error is the command's, recorded in a list as the command
// would run. A proxy target runs at once, compiling or not (§5.4); outside a list the command
// runs at once too, taking the unpacked texels rather than copying them.
void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  guarded([&](Context& c) {
    TexImage image{target, level, internalFormat, width, 1, border, format, type, {}, 1};
    if (c.texImageReadsPixels(image, pixels)) {
      image.texels = c.unpackTexImage(width, 1, format, type, pixels);
    }
    if (target == GL_PROXY_TEXTURE_1D || !c.compilingList()) {
      c.texImage(std::move(image));
      return;
    }
    c.dispatch([image = std::move(image)](Context& k) { k.texImage(image); });
  });
}
void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const GLvoid* pixels) {
  guarded([&](Context& c) {
    TexImage image{target, level, internalFormat, width, height, border, format, type, {}, 2};
    if (c.texImageReadsPixels(image, pixels)) {
      image.texels = c.unpackTexImage(width, height, format, type, pixels);
    }
    if (target == GL_PROXY_TEXTURE_2D || !c.compilingList()) {
      c.texImage(std::move(image));
      return;
    }
    c.dispatch([image = std::move(image)](Context& k) { k.texImage(image); });
  });
}
void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                GLenum format, GLenum type, const GLvoid* pixels) {
  guarded([&](Context& c) {
    TexSubImage image{target, level, xoffset, 0, width, 1, format, type, {}, 1};
    if (Context::texSubImageError(image) == GL_NO_ERROR) {
      image.texels = c.unpackTexImage(width, 1, format, type, pixels);
    }
    c.dispatch([image = std::move(image)](Context& k) { k.texSubImage(image); });
  });
}
void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                GLsizei width, GLsizei height, GLenum format, GLenum type,
                                const GLvoid* pixels) {
  guarded([&](Context& c) {
    TexSubImage image{target, level, xoffset, yoffset, width, height, format, type, {}, 2};
    if (Context::texSubImageError(image) == GL_NO_ERROR) {
      image.texels = c.unpackTexImage(width, height, format, type, pixels);
    }
    c.dispatch([image = std::move(image)](Context& k) { k.texSubImage(image); });
  });
}
void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalFormat, GLint x,
                                 GLint y, GLsizei width, GLint border) {
  record([=](Context& c) {
    c.copyTexImage(target, level, static_cast<GLint>(internalFormat), x, y, width, 1, border, 1);
  });
}
void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalFormat, GLint x,
                                 GLint y, GLsizei width, GLsizei height, GLint border) {
  record([=](Context& c) {
    c.copyTexImage(target, level, static_cast<GLint>(internalFormat), x, y, width, height, border,
                   2);
  });
}
void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                    GLsizei width) {
  record([=](Context& c) { c.copyTexSubImage(target, level, xoffset, 0, x, y, width, 1, 1); });
}
void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                    GLint x, GLint y, GLsizei width, GLsizei height) {
  record([=](Context& c) {
    c.copyTexSubImage(target, level, xoffset, yoffset, x, y, width, height, 2);
  });
}
void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures,
                                     const GLclampf* priorities) {
  guarded([&](Context& c) {
    // Compiled into lists (GL 2.1 §5.4 does not exempt it), with the arrays' values.
    std::vector<GLuint> names;
    std::vector<GLclampf> values;
    if (n > 0 && textures != nullptr && priorities != nullptr) {
      names.assign(textures, textures + n);
      values.assign(priorities, priorities + n);
    }
    c.dispatch([n, names = std::move(names), values = std::move(values)](Context& k) {
      k.prioritizeTextures(n, names.empty() ? nullptr : names.data(),
                           values.empty() ? nullptr : values.data());
    });
  });
}
GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures,
                                           GLboolean* residences) {
  return guarded(GLboolean{GL_FALSE}, [&](Context& c) -> GLboolean {
    return c.areTexturesResident(n, textures, residences);
  });
}
void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) { answer(c.getTexParameter(target, pname), params); });
}
void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  guarded([&](Context& c) { answer(c.getTexParameter(target, pname), params); });
}
void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                         GLfloat* params) {
  guarded([&](Context& c) { answer(c.getTexLevelParameter(target, level, pname), params); });
}
void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  guarded([&](Context& c) { answer(c.getTexLevelParameter(target, level, pname), params); });
}
// glGetTexImage runs at once, compiling or not (GL 2.1 §5.4: a query).
void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                              GLvoid* pixels) {
  guarded([&](Context& c) { c.getTexImage(target, level, format, type, pixels); });
}
void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) { answer(c.getTexEnv(target, pname), params); });
}
void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  guarded([&](Context& c) { answer(c.getTexEnv(target, pname), params); });
}
// glTexGen*: every form as doubles; the planes only by the v forms.
void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  record([=](Context& c) { c.texGen(coord, pname, {param, 0.0, 0.0, 0.0}); });
}
void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  glTexGend(coord, pname, static_cast<GLdouble>(param));
}
void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) {
  glTexGend(coord, pname, static_cast<GLdouble>(param));
}
void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  if (params) {
    record([=, v = planeParam(pname, params)](Context& c) { c.texGen(coord, pname, v); });
  }
}
void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, v = planeParam(pname, params)](Context& c) { c.texGen(coord, pname, v); });
  }
}
void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  if (params) {
    record([=, v = planeParam(pname, params)](Context& c) { c.texGen(coord, pname, v); });
  }
}
void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  guarded([&](Context& c) { answer(c.getTexGen(coord, pname), params); });
}
void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) { answer(c.getTexGen(coord, pname), params); });
}
void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  guarded([&](Context& c) { answer(c.getTexGen(coord, pname), params); });
}
// glTexParameter*: every form as floats (enum values are exact), as Mesa's
// _mesa_texture_parameter* convert them: an integer vector's colour by GL 2.1 table 2.9.
void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  record([=](Context& c) { c.texParameter(target, pname, {param, 0.0f, 0.0f, 0.0f}, false); });
}
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  glTexParameterf(target, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, v = vectorParam(pname == GL_TEXTURE_BORDER_COLOR, params)](Context& c) {
      c.texParameter(target, pname, v, true);
    });
  }
}
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (params) {
    record([=, v = vectorParam(pname == GL_TEXTURE_BORDER_COLOR, params)](Context& c) {
      c.texParameter(target, pname, v, true);
    });
  }
}
// glTexEnv*: as Mesa, every form through the float vector (a scalar GL_TEXTURE_ENV_COLOR sets
// (param, 0, 0, 0)).
void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  record([=](Context& c) { c.texEnv(target, pname, {param, 0.0f, 0.0f, 0.0f}); });
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  glTexEnvf(target, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, v = vectorParam(pname == GL_TEXTURE_ENV_COLOR, params)](Context& c) {
      c.texEnv(target, pname, v);
    });
  }
}
void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (params) {
    record([=, v = vectorParam(pname == GL_TEXTURE_ENV_COLOR, params)](Context& c) {
      c.texEnv(target, pname, v);
    });
  }
}

}  // extern "C"
