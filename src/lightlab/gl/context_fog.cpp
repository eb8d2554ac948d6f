// glFog's state (context_fog.h): the checks of Mesa's _mesa_Fogfv, in its order, and the
// pipeline's Fog for a draw.
#include "lightlab/gl/context_fog.h"

#include <algorithm>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

void FogAttrib::set(Context& c, GLenum pname, const GLfloat* params) {
  if (c.refuses()) return;
  FogAttrib& fog = c.fog;
  switch (pname) {
    case GL_FOG_MODE: {
      // An enum given as a float (glFogf) or an integer (glFogi) converts to GLint first (a
      // value GLint cannot hold, or NaN, names no mode: converting it would be undefined).
      const float v = params[0];
      const bool fits = v > -2147483648.0f && v < 2147483648.0f;
      const auto mode = fits ? static_cast<GLenum>(static_cast<GLint>(v)) : GLenum{GL_NONE};
      if (c.reject(mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2, GL_INVALID_ENUM)) {
        return;
      }
      fog.mode = mode;
      return;
    }
    case GL_FOG_DENSITY:
      // GL 2.1 §3.10: a negative density is an error (NaN passes, as in Mesa's test).
      if (c.reject(params[0] < 0.0f, GL_INVALID_VALUE)) return;
      fog.density = params[0];
      return;
    case GL_FOG_START:
      fog.start = params[0];
      return;
    case GL_FOG_END:
      fog.end = params[0];
      return;
    case GL_FOG_INDEX:
      fog.index = params[0];
      return;
    case GL_FOG_COLOR:
      for (int k = 0; k < 4; ++k) fog.color[k] = std::clamp(params[k], 0.0f, 1.0f);
      return;
    default:
      c.error(GL_INVALID_ENUM);
      return;
  }
}

std::optional<Fog> FogAttrib::forDraw() const {
  if (!enabled) return std::nullopt;
  Fog f;
  f.mode = mode == GL_LINEAR ? FogMode::Linear : mode == GL_EXP2 ? FogMode::Exp2 : FogMode::Exp;
  f.density = density;
  f.start = start;
  f.end = end;
  f.color = color;
  return f;
}

}  // namespace lightlab::gl
