// The polygon rasterization state of liblightlab-gl (GL 2.1 §3.5.4–§3.5.7, table 6.13): polygon
// mode per face, polygon offset, the polygon stipple, and the current edge flag (§2.6.2) with
// the flags of the vertices between glBegin and glEnd. Read by context_polygon.cpp (the
// unfilled stage) and pipelineState(); glGet reads it through the query table.
#pragma once

#include <memory>
#include <vector>

#include <GL/gl.h>

#include "lightlab/raster/polygon.h"

namespace lightlab::gl {

/// glPushAttrib groups: modes, offset and stipple switch GL_POLYGON_BIT (the three offset
/// switches and GL_POLYGON_STIPPLE also GL_ENABLE_BIT); the pattern GL_POLYGON_STIPPLE_BIT.
struct PolygonAttrib {
  GLenum frontMode = GL_FILL, backMode = GL_FILL;  ///< glPolygonMode
  float offsetFactor = 0.0f, offsetUnits = 0.0f;   ///< glPolygonOffset, as given
  bool offsetFill = false, offsetLine = false, offsetPoint = false;
  bool stippleEnabled = false;  ///< GL_POLYGON_STIPPLE
  /// glPolygonStipple's pattern (initially every bit set), shared with the states drawn with it.
  std::shared_ptr<const raster::PolygonStipple> stipple = [] {
    auto p = std::make_shared<raster::PolygonStipple>();
    p->rows.fill(0xffffffffu);
    return std::shared_ptr<const raster::PolygonStipple>(std::move(p));
  }();
  bool unfilled() const { return frontMode != GL_FILL || backMode != GL_FILL; }
};

/// Each batch vertex's edge flag, in glBegin order: the current one (SmallState::edgeFlag, set
/// by glEdgeFlag and the edge-flag array) when the vertex was given.
struct EdgeFlagState {
  std::vector<bool> batch;
};

}  // namespace lightlab::gl
