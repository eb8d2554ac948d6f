// Clipping (GL 2.1 §2.12), pure geometry: vertices in, vertices out. Triangles are clipped
// against the near and far planes and the guard band |x|, |y| ≤ kGuardBand · w (their pieces stay
// within a few viewports of the screen); lines and points against the view volume; all three
// against the enabled user clip planes first (Pipeline::triangle, line, point). Every vertex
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

// User clip planes (GL 2.1 §2.12), as Mesa's draw module clips against them
// (draw_pipe_clip.c): the distance d = plane · p_clip (x, y, z, w products summed in that
// order), d ≥ 0 inside, planes in index order; a new vertex is interpolated from the vertex
// outside toward the one inside, t = d_out / (d_out − d_in), every attribute linearly in clip
// space. `mask`: bit i for planes[i].
float userPlaneDistance(const glm::vec4& plane, const glm::vec4& c);
// The polygon `poly` (in order) cut by every plane of mask (Sutherland–Hodgman); fewer than
// three vertices left: nothing.
void clipToUserPlanes(std::vector<Vertex>& poly, std::vector<Vertex>& scratch, unsigned mask,
                      const glm::vec4* planes);
// The segment a–b cut by the planes (each end moved in from its own side, as Mesa's
// do_clip_line); false when nothing is left.
bool clipSegmentToUserPlanes(Vertex& a, Vertex& b, unsigned mask, const glm::vec4* planes);
// Whether the point c is inside every plane of mask.
bool insideUserPlanes(const glm::vec4& c, unsigned mask, const glm::vec4* planes);

}  // namespace lightlab::raster
