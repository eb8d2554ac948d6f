#include "lightlab/gl/assembly.h"

namespace lightlab::gl {

bool isPrimitiveMode(GLenum mode) {
  switch (mode) {
    case GL_POINTS:
    case GL_LINES:
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
    case GL_TRIANGLES:
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN:
    case GL_QUADS:
    case GL_QUAD_STRIP:
    case GL_POLYGON:
      return true;
    default:
      return false;
  }
}

std::vector<Primitive> assemble(GLenum mode, std::size_t vertexCount, bool indexed, bool clipped) {
  std::vector<Primitive> out;
  const auto n = static_cast<std::uint32_t>(vertexCount);
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, int provoking,
                 std::uint8_t edges = 0b111) {
    const std::uint32_t v[3] = {a, b, c};
    out.push_back({{a, b, c}, 3, provoking, v[provoking], edges});
  };
  auto line = [&](std::uint32_t a, std::uint32_t b) { out.push_back({{a, b, 0}, 2, 1, b}); };
  switch (mode) {
    case GL_POINTS:
      for (std::uint32_t i = 0; i < n; ++i) out.push_back({{i, 0, 0}, 1, 0, i});
      break;
    case GL_LINES:
      for (std::uint32_t i = 0; i + 1 < n; i += 2) line(i, i + 1);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (std::uint32_t i = 0; i + 1 < n; ++i) line(i, i + 1);
      // GL 2.1 table 2.12: the closing segment's provoking vertex is vertex 1 (the first).
      if (mode == GL_LINE_LOOP && n >= 2) line(n - 1, 0);
      break;
    case GL_TRIANGLES:
      for (std::uint32_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2, 2);
      break;
    case GL_TRIANGLE_STRIP:
      // Odd triangles swap their first two vertices to keep the strip's winding.
      for (std::uint32_t i = 0; i + 2 < n; ++i) tri(i + (i & 1u), i + 1 - (i & 1u), i + 2, 2);
      break;
    case GL_TRIANGLE_FAN:
      for (std::uint32_t i = 0; i + 2 < n; ++i) tri(0, i + 1, i + 2, 2);
      break;
    case GL_QUADS:
      for (std::uint32_t i = 0; i + 3 < n; i += 4) {
        if (indexed || clipped) {
          // Mesa's indexed quads (gallium's u_indices) and its draw module's clipped ones:
          // (v0, v1, v3), (v1, v2, v3), the diagonal v1–v3.
          tri(i, i + 1, i + 3, 2, 0b101);
          tri(i + 1, i + 2, i + 3, 2, 0b011);
          continue;
        }
        tri(i, i + 1, i + 2, 2, 0b011);
        out.back().flatFrom = i + 3;
        tri(i, i + 2, i + 3, 2, 0b110);
      }
      break;
    case GL_QUAD_STRIP:
      for (std::uint32_t i = 0; i + 3 < n; i += 2) {
        // llvmpipe's order (a folded quad shows its second triangle where the two overlap), or
        // Mesa's draw module's for a clipped batch.
        if (clipped) {
          tri(i + 2, i, i + 3, 2, 0b101);
          tri(i, i + 1, i + 3, 2, 0b011);
        } else {
          tri(i, i + 1, i + 3, 2, 0b011);
          tri(i + 2, i, i + 3, 2, 0b101);
        }
      }
      break;
    case GL_POLYGON:
      // draw_decompose_tmp.h's flags: the outer edge (v_{i+1}, v_{i+2}) always, (v0, v1) on the
      // first triangle, (v_{n−1}, v0) on the last.
      for (std::uint32_t i = 0; i + 2 < n; ++i) {
        tri(i + 1, i + 2, 0, 2,
            std::uint8_t(0b001 | (i == 0 ? 0b100 : 0) | (i + 3 == n ? 0b010 : 0)));
      }
      break;
    default:
      break;
  }
  return out;
}

}  // namespace lightlab::gl
