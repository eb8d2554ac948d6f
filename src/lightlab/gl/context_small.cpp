// The glGet and glIsEnabled rows of small_state.h's state, the framebuffer's fixed answers
// (no index, aux or stereo buffers, no samples) and the 1.2–1.3 limits and transposed matrices,
// each as Mesa 22.3's RGBA OSMesa context answers it (tests/gl get_all compares every one).
#include <glm/matrix.hpp>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {

using Kind = QueryValue::Kind;
using C = const Context&;

void transposed(double* out, const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[r * 4 + c] = static_cast<double>(m[c][r]);
  }
}

}  // namespace

void smallQueries(std::vector<QueryEntry>& t) {
  const std::vector<QueryEntry> rows = {
      {GL_CURRENT_INDEX, Kind::Float, 1, [](C c, GLenum, double* v) { v[0] = c.small.index; }},
      // Mesa keeps the flag as a float attribute and reports it true only when it is 1.0.
      {GL_EDGE_FLAG, Kind::Boolean, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.edgeFlag == GL_TRUE ? 1.0 : 0.0; }},
      {GL_INDEX_CLEAR_VALUE, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.clearIndex; }},
      // the unsigned mask as Mesa's glGet reads it: an integer (~0u is −1)
      {GL_INDEX_WRITEMASK, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = static_cast<GLint>(c.small.indexMask); }},
      {GL_DRAW_BUFFER, Kind::Enum, 1, [](C c, GLenum, double* v) { v[0] = c.small.drawBuffer; }},
      {GL_READ_BUFFER, Kind::Enum, 1, [](C c, GLenum, double* v) { v[0] = c.small.readBuffer; }},
      {GL_INDEX_ARRAY_TYPE, Kind::Enum, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.indexArray.type; }},
      {GL_INDEX_ARRAY_STRIDE, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.indexArray.stride; }},
      {GL_EDGE_FLAG_ARRAY_STRIDE, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.edgeFlagArray.stride; }},
      {GL_PERSPECTIVE_CORRECTION_HINT, Kind::Enum, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.perspectiveHint; }},
      {GL_POINT_SMOOTH_HINT, Kind::Enum, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.pointSmoothHint; }},
      {GL_LINE_SMOOTH_HINT, Kind::Enum, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.lineSmoothHint; }},
      {GL_POLYGON_SMOOTH_HINT, Kind::Enum, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.polygonSmoothHint; }},
      {GL_TEXTURE_COMPRESSION_HINT, Kind::Enum, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.textureCompressionHint; }},
      {GL_SAMPLE_COVERAGE_VALUE, Kind::Float, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.sampleCoverageValue; }},
      {GL_SAMPLE_COVERAGE_INVERT, Kind::Boolean, 1,
       [](C c, GLenum, double* v) { v[0] = c.small.sampleCoverageInvert ? 1.0 : 0.0; }},
      // The framebuffer's constants: RGBA, single-buffered, mono, no aux buffers or samples.
      {GL_INDEX_BITS, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      {GL_INDEX_MODE, Kind::Boolean, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      {GL_AUX_BUFFERS, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      {GL_STEREO, Kind::Boolean, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      {GL_SAMPLE_BUFFERS, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      {GL_SAMPLES, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      // One texture unit (Mesa: 8; docs/gl.md).
      {GL_ACTIVE_TEXTURE, Kind::Enum, 1, [](C, GLenum, double* v) { v[0] = GL_TEXTURE0; }},
      {GL_CLIENT_ACTIVE_TEXTURE, Kind::Enum, 1, [](C, GLenum, double* v) { v[0] = GL_TEXTURE0; }},
      {GL_MAX_TEXTURE_UNITS, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 1; }},
      {GL_NUM_COMPRESSED_TEXTURE_FORMATS, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 0; }},
      // GL 1.2's recommended glDrawRangeElements sizes: Mesa's 3000.
      {GL_MAX_ELEMENTS_VERTICES, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 3000; }},
      {GL_MAX_ELEMENTS_INDICES, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = 3000; }},
      // GL 1.3's row-major matrices, converted as the column-major ones (Mesa's FLOAT_TO_INT).
      {GL_TRANSPOSE_MODELVIEW_MATRIX, Kind::Normalized, 16,
       [](C c, GLenum, double* v) { transposed(v, c.modelview()); }},
      {GL_TRANSPOSE_PROJECTION_MATRIX, Kind::Normalized, 16,
       [](C c, GLenum, double* v) { transposed(v, c.projection()); }},
      {GL_TRANSPOSE_TEXTURE_MATRIX, Kind::Normalized, 16,
       [](C c, GLenum, double* v) { transposed(v, c.textureMatrix()); }},
  };
  t.insert(t.end(), rows.begin(), rows.end());
}

void smallCapabilities(std::vector<CapabilityEntry>& t) {
  // The index and edge-flag arrays, glEnable(Client)State's; glEnable takes every client array
  // as Mesa's compatibility context does (context_caps.cpp).
  t.push_back({GL_INDEX_ARRAY, [](C c, GLenum) { return c.small.indexArray.enabled; },
               [](Context& c, GLenum cap, bool on) { c.clientState(cap, on); }});
  t.push_back({GL_EDGE_FLAG_ARRAY, [](C c, GLenum) { return c.small.edgeFlagArray.enabled; },
               [](Context& c, GLenum cap, bool on) { c.clientState(cap, on); }});
}

}  // namespace lightlab::gl
