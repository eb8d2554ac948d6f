#include "lightlab/raster/triangle_setup.h"

#include "lightlab/raster/clip.h"

namespace lightlab::raster {

std::size_t TriangleSetup::clipAndSetup(const PipelineState& s, const std::uint32_t (&idx)[3],
                                        std::uint32_t provoking, std::uint32_t state) {
  poly.clear();
  for (std::uint32_t i : idx) poly.push_back(frame.vertexPool[i]);
  clipTriangle(poly, scratch);
  if (poly.size() < 3) return 0;
  if (s.shadeMode == ShadeMode::Flat) {
    const Vertex& pv = frame.vertexPool[provoking];
    for (Vertex& u : poly) {
      u.front = pv.front;
      u.back = pv.back;
      u.frontSecondary = pv.frontSecondary;
      u.backSecondary = pv.backSecondary;
    }
  }
  // The clipped polygon's vertices join the pool (interpolated ones are new).
  const std::uint32_t base = vertex.addVertices(s, poly.data(), poly.size(), true);
  polygon.resize(poly.size());
  for (std::size_t i = 0; i < poly.size(); ++i) {
    polygon[i] = base + std::uint32_t(i);
    if (frame.outcodes[polygon[i]] == kUnusable) return 0;
  }
  bool useBack = false;
  if (!faceAndCull(s, polygon.data(), polygon.size(), useBack)) return 0;
  std::size_t drawn = 0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const std::uint32_t piece[3] = {polygon[0], polygon[i], polygon[i + 1]};
    Triangle t;
    if (!setup(piece, 0, useBack, state, t)) continue;
    const std::size_t index = frame.addTriangles(1);
    frame.triangles[index] = t;
    frame.tileRects[index] = frame.tileRect(t.fixed.minX, t.fixed.minY, t.fixed.maxX, t.fixed.maxY);
    ++drawn;
  }
  return drawn;
}

}  // namespace lightlab::raster
