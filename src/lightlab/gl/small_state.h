// The state of OpenGL 1.1's small entry points (and the 1.2–1.3 ones programs call) that draw
// nothing of their own in an RGBA context, kept and answered as Mesa 22.3's RGBA OSMesa context
// keeps and answers it: the colour index state (glIndex, glClearIndex, glIndexMask,
// glIndexPointer), the edge flag and its array (glEdgeFlag, glEdgeFlagPointer: state here; the
// polygon mode reads it), the draw and read buffers of a single-buffered context, the hints,
// GL 1.3's sample coverage and the one texture unit. In: those entry points (api_small.cpp);
// out: their glGet and glIsEnabled rows (context_small.cpp).
#pragma once

#include <GL/gl.h>

#include <array>

#include <glm/vec3.hpp>

namespace lightlab::gl {

/// glIndexPointer's array (GL 2.1 §2.8): GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT or
/// GL_DOUBLE indices.
struct IndexArray {
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  bool enabled = false;
};

/// glEdgeFlagPointer's array: one GLboolean per vertex.
struct EdgeFlagArray {
  GLsizei stride = 0;
  const void* pointer = nullptr;
  bool enabled = false;
};

/// The fields, with the glPushAttrib group each belongs to (GL 2.1 tables 6.5–6.40).
struct SmallState {
  float index = 1.0f;            ///< GL_CURRENT_INDEX (current)
  GLboolean edgeFlag = GL_TRUE;  ///< GL_EDGE_FLAG as given: Mesa reports it true iff == 1 (current)
  GLint clearIndex = 0;    ///< GL_INDEX_CLEAR_VALUE, truncated as Mesa stores it (color-buffer)
  GLuint indexMask = ~0u;  ///< GL_INDEX_WRITEMASK (color-buffer)
  GLenum drawBuffer = GL_FRONT;           ///< GL_DRAW_BUFFER (color-buffer)
  GLenum readBuffer = GL_FRONT;           ///< GL_READ_BUFFER (pixel)
  IndexArray indexArray;                  ///< GL_INDEX_ARRAY* (client vertex-array)
  EdgeFlagArray edgeFlagArray;            ///< GL_EDGE_FLAG_ARRAY* (client vertex-array)
  GLenum perspectiveHint = GL_DONT_CARE;  ///< the hints (hint); GL_FOG_HINT is fog's
  GLenum pointSmoothHint = GL_DONT_CARE;
  GLenum lineSmoothHint = GL_DONT_CARE;
  GLenum polygonSmoothHint = GL_DONT_CARE;
  GLenum textureCompressionHint = GL_DONT_CARE;
  /// glMaterial's GL_COLOR_INDEXES (ambient, diffuse, specular indices), front and back
  /// (lighting)
  std::array<glm::vec3, 2> colorIndexes{{{0.0f, 1.0f, 1.0f}, {0.0f, 1.0f, 1.0f}}};
  float sampleCoverageValue = 1.0f;   ///< GL_SAMPLE_COVERAGE_VALUE, clamped (multisample)
  bool sampleCoverageInvert = false;  ///< (multisample)
};

}  // namespace lightlab::gl
