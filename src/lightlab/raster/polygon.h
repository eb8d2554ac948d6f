// Polygon rasterization state beyond facing and culling (GL 2.1 §3.5.5–§3.5.7): polygon offset,
// as llvmpipe computes it (the depth slope from the triangle's float window coordinates and the
// minimum resolvable difference of the depth buffer), and the polygon stipple, a 32×32 mask in
// window coordinates that the fragment stage applies to triangles. In: clip-space vertices and
// a PipelineState; out: an offset in window depth, a clip position carrying it, a mask bit.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec4.hpp>

namespace lightlab::raster {

struct PipelineState;

/// glPolygonOffset(factor, units) in window depth: o = m·factor + r·units, with m the triangle's
/// larger |∂z/∂x|, |∂z/∂y| and r the depth buffer's minimum resolvable difference — llvmpipe's
/// units are (float)(units · mrd · 2) with mrd = 1/(2^bits − 1) (lp_state_setup.c); `units`
/// here is that product, already in window depth.
struct PolygonOffset {
  float factor = 0.0f;
  float units = 0.0f;
  bool operator==(const PolygonOffset&) const = default;
};

/// The minimum resolvable difference llvmpipe multiplies units by for a `depthBits`-bit unsigned
/// normalized depth buffer (u_format's util_get_depth_format_mrd: 24 bits without one), times
/// the 2 of lp_state_setup.c, in double, as Mesa computes it.
double polygonOffsetUnitScale(int depthBits);

/// glPolygonStipple's pattern: rows[y mod 32] holds window row y, its most significant bit for
/// x mod 32 = 0 (Mesa's ctx->PolygonStipple after unpacking).
struct PolygonStipple {
  std::array<std::uint32_t, 32> rows{};
  bool operator==(const PolygonStipple&) const = default;
};

/// Whether the stipple lets window pixel (x, y) (x, y ≥ 0) be drawn.
inline bool stippleCovers(const PolygonStipple& p, int x, int y) {
  return ((p.rows[unsigned(y) & 31u] >> (31u - (unsigned(x) & 31u))) & 1u) != 0;
}

/// The offset of the triangle (clip positions c0, c1, c2) in window depth under s's viewport
/// and depth range: llvmpipe's lp_do_offset_tri in float from the window coordinates when every
/// w > 0; for a triangle that crosses w = 0 (which llvmpipe offsets after clipping, on pieces of
/// the same plane) the plane's slopes from the homogeneous coordinates in double. Zero area: the
/// units term alone.
/// drawModule: the arithmetic of Mesa's draw module (draw_pipe_offset.c: e = v0 − v2,
/// f = v1 − v2, |cross(e, f).xy / det|), which offsets every triangle llvmpipe hands to its draw
/// pipeline (unfilled polygons, the polygon stipple: llvmpipe_create_rasterizer_state).
float polygonOffsetDepth(const PipelineState& s, const PolygonOffset& o, const glm::vec4& c0,
                         const glm::vec4& c1, const glm::vec4& c2, bool drawModule = false);

/// Moves clip position c by `dz` in window depth, clamped to [0, 1] as Mesa's draw module's
/// offset stage does per vertex (SATURATE): its z is rewritten so that the vertex stage's
/// projection gives the offset depth (x, y and w unchanged). A depth range of zero width has no
/// depth to move: c is left as it is. w ≤ 0: left as it is (clipping keeps none of it).
void offsetClipDepth(const PipelineState& s, glm::vec4& c, float dz);

}  // namespace lightlab::raster
