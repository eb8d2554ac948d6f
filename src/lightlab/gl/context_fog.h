// Fog's GL state (GL 2.1 table 6.15; glFog, GL_FOG, GL_FOG_HINT) and what a draw hands the
// pipeline from it. glFog's values are checked as Mesa's main/fog.c checks them; the fragment
// stage that applies fog is raster/fog.h.
#pragma once

#include <optional>

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include "lightlab/fixed/fog.h"

namespace lightlab::gl {

class Context;

struct FogAttrib {
  bool enabled = false;  ///< GL_FOG
  GLenum mode = GL_EXP;
  float density = 1.0f, start = 0.0f, end = 1.0f;
  float index = 0.0f;          ///< GL_FOG_INDEX: kept and reported (colour-index mode only)
  glm::vec4 color{0.0f};       ///< clamped to [0, 1] as it is set (what glGet reports, as Mesa)
  GLenum hint = GL_DONT_CARE;  ///< GL_FOG_HINT: reported; fog is per fragment whatever it says

  /// glFogfv after the entry point's conversion to floats: params holds paramCount(pname)
  /// values. GL_INVALID_ENUM for an unknown pname or mode, GL_INVALID_VALUE for a negative
  /// density; GL_INVALID_OPERATION between Begin and End. Nothing changes on an error.
  static void set(Context& c, GLenum pname, const GLfloat* params);
  /// Values pname takes: 4 for GL_FOG_COLOR, else 1.
  static int paramCount(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }
  /// The pipeline's fog for a draw: nullopt while GL_FOG is off.
  std::optional<Fog> forDraw() const;
};

}  // namespace lightlab::gl
