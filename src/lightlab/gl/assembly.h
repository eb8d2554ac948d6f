// Primitive assembly of glBegin/glEnd: which vertices of a batch form which triangles, lines
// and points, in Mesa's order (gallium draw_decompose_tmp.h with the last vertex provoking), and
// which vertex flat shading reads (GL 2.1 table 2.12). Pure index arithmetic, no GL state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <GL/gl.h>

namespace lightlab::gl {

/// One primitive of a batch: `count` (1, 2 or 3) indices into the batch's vertices, in the order
/// they are drawn (which keeps the batch's winding), and the position (0..count−1) of the
/// provoking vertex among them. flatFrom: the batch vertex whose colours flat shading shows —
/// index[provoking] except for a quad's first triangle, which shows its quad's last vertex.
struct Primitive {
  std::uint32_t index[3] = {0, 0, 0};
  int count = 0;
  int provoking = 0;
  std::uint32_t flatFrom = 0;
  /// A triangle's boundary edges, as Mesa's draw module flags them (DRAW_PIPE_EDGE_FLAG_i):
  /// bit i for the edge from index[i] to index[(i + 1) % 3] when it is an edge of the glBegin
  /// primitive, not a diagonal that splitting a quad or polygon made. glPolygonMode draws only
  /// these (and of them only those whose first vertex's edge flag is set).
  std::uint8_t edges = 0b111;
};

/// True for the ten glBegin modes (GL_POINTS … GL_POLYGON).
bool isPrimitiveMode(GLenum mode);

/// The primitives of `vertexCount` vertices drawn as `mode` (a glBegin mode). Incomplete
/// primitives are dropped as GL drops them (a 2-vertex GL_TRIANGLES batch draws nothing).
/// - Triangle strip i: (i, i+1, i+2) for even i, (i+1, i, i+2) for odd i; fan i: (0, i+1, i+2).
/// - Quad (v0..v3): (v0, v1, v2), (v0, v2, v3), both flat-shaded with v3's colours — Mesa 22's
///   split (measured: the diagonal v0–v2 interpolates, GL 2.1 table 2.12's vertex 4i+4 shows);
///   with `indexed` (glDrawElements) (v0, v1, v3), (v1, v2, v3), as Mesa splits indexed quads
///   (gallium's u_indices, last vertex provoking; measured: the diagonal v1–v3 interpolates),
///   and so with `clipped` (below);
///   quad strip pair i (v0 = 2i): (v0, v1, v3), then (v2, v0, v3), both provoked by v3 —
///   llvmpipe's order (lp_setup_vbuf.c), which shows where a folded quad's triangles overlap.
/// - Polygon: (v_{i+1}, v_{i+2}, v0) — a fan about vertex 0, which provokes.
/// - Line loop: the strip plus (v_{n−1}, v0), whose provoking vertex is v0.
/// clipped: the batch is one Mesa clips (a vertex outside an enabled user clip plane): its draw
/// module then decomposes quad strips itself, (v2, v0, v3) before (v0, v1, v3)
/// (draw_decompose_tmp.h), rather than llvmpipe's setup.
std::vector<Primitive> assemble(GLenum mode, std::size_t vertexCount, bool indexed = false,
                                bool clipped = false);

}  // namespace lightlab::gl
