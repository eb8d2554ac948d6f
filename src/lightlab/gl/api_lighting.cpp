// The lighting entry points (GL 2.1 §2.14): glMaterial, glLight, glLightModel and glColorMaterial
// and their getters, their vector arguments copied at call time (api.cpp says how every entry
// point converts and forwards to the current Context).
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

// The vector setters copy as many values as pname takes, at call time (a display list keeps
// the values, not the pointer). count 0 (an unknown pname) copies nothing: the call then fails
// with GL_INVALID_ENUM when it runs.
std::array<GLfloat, 4> copyParams(const GLfloat* p, int count) {
  std::array<GLfloat, 4> out{};
  for (int k = 0; k < count && p; ++k) out[static_cast<std::size_t>(k)] = p[k];
  return out;
}

bool isColorParam(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}

// An integer vector as floats: colours linearly (table 2.9), everything else as is.
std::array<GLfloat, 4> intParams(GLenum pname, const GLint* p, int count) {
  std::array<GLfloat, 4> out{};
  for (int k = 0; k < count && p; ++k) {
    out[static_cast<std::size_t>(k)] =
        isColorParam(pname) ? intToFloat(p[k]) : static_cast<float>(p[k]);
  }
  return out;
}

}  // namespace

extern "C" {

void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyParams(params, Context::materialParamCount(pname))](Context& c) {
      c.material(face, pname, p.data());
    });
  }
}
void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  // The scalar form takes GL_SHININESS only (GL 2.1 §2.14.2).
  record([=](Context& c) {
    if (pname != GL_SHININESS) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.material(face, pname, &param);
  });
}
void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = intParams(pname, params, Context::materialParamCount(pname))](Context& c) {
      c.material(face, pname, p.data());
    });
  }
}
void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  glMaterialf(face, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  record([=](Context& c) { c.colorMaterial(face, mode); });
}

void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyParams(params, Context::lightParamCount(pname))](Context& c) {
      c.light(light, pname, p.data());
    });
  }
}
void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  record([=](Context& c) {
    // The scalar form takes the scalar parameters only.
    if (Context::lightParamCount(pname) != 1) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.light(light, pname, &param);
  });
}
void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = intParams(pname, params, Context::lightParamCount(pname))](Context& c) {
      c.light(light, pname, p.data());
    });
  }
}
void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
  glLightf(light, pname, static_cast<GLfloat>(param));
}

void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyParams(params, Context::lightModelParamCount(pname))](Context& c) {
      c.lightModel(pname, p.data());
    });
  }
}
void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  record([=](Context& c) {
    if (Context::lightModelParamCount(pname) != 1) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.lightModel(pname, &param);
  });
}
void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = intParams(pname, params, Context::lightModelParamCount(pname))](Context& c) {
      c.lightModel(pname, p.data());
    });
  }
}
void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  glLightModelf(pname, static_cast<GLfloat>(param));
}

// The getters read into a local array first: a NULL params is validated and receives nothing.
void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getLight(light, pname, v) || params == nullptr) return;
    std::copy_n(v, Context::lightParamCount(pname), params);
  });
}
void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getLight(light, pname, v) || params == nullptr) return;
    for (int k = 0; k < Context::lightParamCount(pname); ++k) {
      params[k] =
          isColorParam(pname) ? floatToInt(static_cast<double>(v[k])) : static_cast<GLint>(v[k]);
    }
  });
}
void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getMaterial(face, pname, v) || params == nullptr) return;
    std::copy_n(v, Context::materialParamCount(pname), params);
  });
}
void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getMaterial(face, pname, v) || params == nullptr) return;
    for (int k = 0; k < Context::materialParamCount(pname); ++k) {
      params[k] = isColorParam(pname) ? floatToInt(static_cast<double>(v[k]))
                                      : static_cast<GLint>(std::lround(v[k]));
    }
  });
}

}  // extern "C"
