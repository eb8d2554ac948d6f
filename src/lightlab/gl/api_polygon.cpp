// The polygon entry points: glPolygonMode, glPolygonOffset, glPolygonStipple (its pattern
// unpacked under the unpack modes when the command is issued, as Mesa's
// _mesa_unpack_polygon_stipple does, so a display list keeps the pattern of its compilation),
// glGetPolygonStipple (executed at once, never compiled: GL 2.1 §5.4) and the edge flag
// (api.cpp says how every entry point converts and forwards to the current Context).
#include <GL/gl.h>

#include <memory>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  record([=](Context& c) { c.polygonMode(face, mode); });
}
void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  record([=](Context& c) { c.polygonOffset(factor, units); });
}
void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
  guarded([&](Context& c) {
    auto bits = std::make_shared<const std::vector<float>>(
        mask != nullptr
            ? lightlab::gl::unpackImage(c.unpackModes(), 32, 32, GL_COLOR_INDEX, GL_BITMAP, mask)
            : std::vector<float>(32 * 32, 0.0f));
    c.dispatch([=](Context& k) { k.polygonStipple(*bits); });
  });
}
void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) {
  guarded([&](Context& c) {
    if (mask != nullptr) c.getPolygonStipple(mask);
  });
}
// glEdgeFlag, glEdgeFlagv: api_small.cpp (SmallState::edgeFlag).

}  // extern "C"
