// Per-pixel (Phong) lighting of a triangle's fragments: see TriangleRasterizer (triangles.h).
#include <algorithm>

#include "lightlab/lighting/shade.h"
#include "lightlab/raster/triangles.h"

namespace lightlab::raster {

std::size_t TriangleRasterizer::rasterizePerPixel(const Triangle& t, const PipelineState& s, int x0,
                                                  int y0, int x1, int y1) {
  static const LightingState kDefaultLighting;
  const LightingState& lighting = s.lighting ? *s.lighting : kDefaultLighting;
  constexpr std::size_t kCapacity = detail::FragmentSink::kCapacity;
  detail::FragmentSink sink;
  float out[8][kCapacity];  // primary RGBA, secondary RGBA
  auto shadeSink = [&] {
    const std::size_t n = sink.count;
    const VertexBatch vb{n,          sink.in[0], sink.in[1], sink.in[2], sink.in[3], sink.in[4],
                         sink.in[5], sink.in[6], sink.in[7], sink.in[8], sink.in[9]};
    ShadedBatch shaded;
    (t.backFacing() ? shaded.back : shaded.front) = {out[0], out[1], out[2], out[3]};
    (t.backFacing() ? shaded.backSecondary : shaded.frontSecondary) = {out[4], out[5], out[6],
                                                                       out[7]};
    shadeBatch(lighting, vb, shaded, s.variant);
    for (std::size_t i = 0; i < n; ++i) {
      writeColor(s, sink.pixel[i], {out[0][i], out[1][i], out[2][i], out[3][i]},
                 {out[4][i], out[5][i], out[6][i]}, {sink.st[0][i], sink.st[1][i]});
    }
    sink.count = 0;
  };
  sink.full = [](void* context) { (*static_cast<decltype(shadeSink)*>(context))(); };
  sink.context = &shadeSink;
  const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
  std::size_t count = 0;
  if (simd && std::min(x1, t.fixed.maxX) - std::max(x0, t.fixed.minX) >= kSpanMinWidth) {
    detail::PerPixelJob j;
    spanCoverage(t, s, x0, y0, x1, y1, true, j.span);
    for (int k = 0; k < 3; ++k) {
      const Vertex& u = *v[k];
      const float a[12] = {u.pEye.x,  u.pEye.y,  u.pEye.z,  u.nEye.x,  u.nEye.y, u.nEye.z,
                           u.color.r, u.color.g, u.color.b, u.color.a, u.st.x,   u.st.y};
      std::copy(a, a + 12, j.attributes[k]);
    }
    j.textured = s.texture != nullptr;
    count = detail::rasterizePerPixelSpan(j, sink);
  } else {
    const DepthPlane depth = depthPlaneOf(t);
    const float invW[3] = {rasterVertices[t.v[0]].invW, rasterVertices[t.v[1]].invW,
                           rasterVertices[t.v[2]].invW};
    glm::vec3 plane[3];
    planesOf(t, plane);
    forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
      count += std::size_t(last - first + 1);
      for (int x = first; x <= last; ++x) {
        const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
        if (!depthTest(s, p, depthAt(depth, x, y))) continue;
        const Weights w = weightsAt(plane, invW, x, y);
        const glm::vec3 pEye = interp<3>(v, w.b, &Vertex::pEye);
        glm::vec3 n = interp<3>(v, w.b, &Vertex::nEye);
        const float len = glm::length(n);
        if (len > 0.0f) n /= len;
        const glm::vec4 color = interp<3>(v, w.b, &Vertex::color);
        const std::size_t i = sink.count++;
        sink.pixel[i] = std::uint32_t(p);
        const float values[10] = {pEye.x, pEye.y,  pEye.z,  n.x,     n.y,
                                  n.z,    color.r, color.g, color.b, color.a};
        for (int k = 0; k < 10; ++k) sink.in[k][i] = values[k];
        if (s.texture) {
          const glm::vec2 st = interp<3>(v, w.b, &Vertex::st);
          sink.st[0][i] = st.x;
          sink.st[1][i] = st.y;
        }
        if (sink.count == kCapacity) shadeSink();
      }
    });
  }
  if (sink.count > 0) shadeSink();
  return count;
}

}  // namespace lightlab::raster
