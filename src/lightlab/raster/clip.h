// Clipping (GL 2.1 §2.12), pure geometry: vertices in, vertices out. Triangles are clipped
// against the near and far planes and the guard band |x|, |y| ≤ kGuardBand · w (their pieces stay
// within a few viewports of the screen); lines and points against the view volume. Every vertex
// attribute is interpolated linearly in clip space.
// Private to raster/ (not installed).
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "lightlab/raster/frame.h"

namespace lightlab::raster {

// a + (b − a)·t for every attribute.
Vertex lerp(const Vertex& a, const Vertex& b, float t);

// The six planes of the view volume, d(v) ≥ 0 inside: near, far, right, left, top, bottom.
float viewVolumeDistance(const glm::vec4& c, int plane);

// Clips the polygon `poly` (a triangle's three vertices, in order) against the near and far
// planes and the guard band (Sutherland–Hodgman); `poly` becomes what is left (fewer than three
// vertices: nothing). `scratch` is working storage.
void clipTriangle(std::vector<Vertex>& poly, std::vector<Vertex>& scratch);

// Clips the segment a–b to the view volume; false when nothing of it is left (lines are clipped,
// not culled).
bool clipSegment(Vertex& a, Vertex& b);

}  // namespace lightlab::raster
