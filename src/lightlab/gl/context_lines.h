// Line and point state beyond width and size (GL 2.1 tables 6.13–6.14): the line stipple,
// GL_LINE_SMOOTH and GL_POINT_SMOOTH — what glLineStipple and glEnable set and glGet reads — and
// what a draw hands the pipeline from it with the width and size (raster/lines.h draws them as
// Mesa 22.3's llvmpipe does). Width and size themselves are RasterAttrib's (context.h).
#pragma once

#include <vector>

#include <GL/gl.h>

#include "lightlab/raster/pipeline.h"

namespace lightlab::gl {

class Context;
struct CapabilityEntry;
struct QueryEntry;

/// glPushAttrib groups: stipple, stippleRepeat, stipplePattern, lineSmooth: GL_LINE_BIT;
/// pointSmooth: GL_POINT_BIT; the three switches also GL_ENABLE_BIT. The smoothing hints are
/// SmallState's (small_state.h).
struct LineAttrib {
  bool stipple = false;              ///< GL_LINE_STIPPLE
  GLint stippleRepeat = 1;           ///< GL_LINE_STIPPLE_REPEAT, in [1, 256]
  GLushort stipplePattern = 0xffff;  ///< GL_LINE_STIPPLE_PATTERN
  bool lineSmooth = false;           ///< GL_LINE_SMOOTH
  bool pointSmooth = false;          ///< GL_POINT_SMOOTH

  /// glLineStipple: factor clamped to [1, 256] as Mesa (main/lines.c) does (GL 2.1 §3.4.2),
  /// never an error but GL_INVALID_OPERATION between Begin and End.
  static void setStipple(Context& c, GLint factor, GLushort pattern);
  /// The capability rows of GL_LINE_STIPPLE, GL_LINE_SMOOTH and GL_POINT_SMOOTH.
  static std::vector<CapabilityEntry> capabilities();
  /// The glGet rows of the stipple.
  static std::vector<QueryEntry> queries();
  /// The pipeline's line and point state for a draw from this and the width and size as set:
  /// Mesa's state tracker clamps both to [1, 255] (GL_LINE_WIDTH_RANGE, GL_POINT_SIZE_RANGE)
  /// and llvmpipe's point setup then takes at least one pixel.
  void forDraw(raster::PipelineState& s, float lineWidth, float pointSize) const;
};

}  // namespace lightlab::gl
