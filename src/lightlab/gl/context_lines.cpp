// glLineStipple, the line and point switches (context_lines.h).
#include "lightlab/gl/context_lines.h"

#include <algorithm>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

// Mesa's maximum point size and line width (llvmpipe's PIPE_CAPF_MAX_POINT_SIZE and
// PIPE_CAPF_MAX_LINE_WIDTH, aliased and smooth alike): GL_*_RANGE's upper end.
constexpr float kMaxWidth = 255.0f;

void LineAttrib::setStipple(Context& c, GLint factor, GLushort pattern) {
  if (c.refuses()) return;
  c.lines.stippleRepeat = std::clamp(factor, 1, 256);
  c.lines.stipplePattern = pattern;
}

std::vector<CapabilityEntry> LineAttrib::capabilities() {
  using C = const Context&;
  return {
      {GL_LINE_STIPPLE, [](C c, GLenum) { return c.lines.stipple; },
       [](Context& c, GLenum, bool on) { c.lines.stipple = on; }},
      {GL_LINE_SMOOTH, [](C c, GLenum) { return c.lines.lineSmooth; },
       [](Context& c, GLenum, bool on) { c.lines.lineSmooth = on; }},
      {GL_POINT_SMOOTH, [](C c, GLenum) { return c.lines.pointSmooth; },
       [](Context& c, GLenum, bool on) { c.lines.pointSmooth = on; }},
  };
}

std::vector<QueryEntry> LineAttrib::queries() {
  using C = const Context&;
  using Kind = QueryValue::Kind;
  return {
      {GL_LINE_STIPPLE_PATTERN, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = c.lines.stipplePattern; }},
      {GL_LINE_STIPPLE_REPEAT, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = c.lines.stippleRepeat; }},
  };
}

void LineAttrib::forDraw(raster::PipelineState& s, float lineWidth, float pointSize) const {
  s.lineWidth = std::clamp(lineWidth, 1.0f, kMaxWidth);
  s.pointSize = std::clamp(pointSize, 1.0f, kMaxWidth);
  s.lineSmooth = lineSmooth;
  s.pointSmooth = pointSmooth;
  s.lineStippleFactor = stipple ? std::uint16_t(stippleRepeat) : std::uint16_t(0);
  s.lineStipplePattern = stipple ? stipplePattern : std::uint16_t(0xffff);
}

}  // namespace lightlab::gl
