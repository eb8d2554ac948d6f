// The per-fragment state of GL 2.1 tables 6.17–6.21 besides the depth test and the masks: the
// alpha test, the stencil test and operations, blending (with the imaging subset's equation and
// constant colour), the logical operation and the stencil clear value, as glGet reports them;
// and the raster::FragmentOps a draw hands to the pipeline. Set by context_fragments.cpp.
#pragma once

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include "lightlab/fixed/fragment_ops.h"

namespace lightlab::gl {

struct FragmentAttrib {
  bool alphaTest = false;
  GLenum alphaFunc = GL_ALWAYS;
  float alphaRef = 0.0f;  ///< clamped to [0, 1]
  bool stencilTest = false;
  GLenum stencilFunc = GL_ALWAYS;
  GLint stencilRef = 0;  ///< as given; clamped to [0, 2^bits − 1] where used and reported
  GLuint stencilValueMask = 0xffu, stencilWriteMask = 0xffu;  ///< (Mesa's initial values)
  GLenum stencilFail = GL_KEEP, depthFail = GL_KEEP, depthPass = GL_KEEP;
  GLint clearStencil = 0;
  bool blend = false;
  GLenum blendSrc = GL_ONE, blendDst = GL_ZERO;
  GLenum blendEquation = GL_FUNC_ADD;
  glm::vec4 blendColor{0.0f};  ///< clamped to [0, 1]
  bool logicOpEnabled = false;
  GLenum logicOp = GL_COPY;
};

/// The pipeline's operations for a framebuffer with `stencilBits` (0 or 8) stencil bits.
FragmentOps fragmentOps(const FragmentAttrib& f, int stencilBits);

}  // namespace lightlab::gl
