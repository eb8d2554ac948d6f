// Normals the ways the lecture teaches them: the face normal of a counter-clockwise triangle,
// vertex normals averaged over adjacent faces (uniform, area or angle weights), welding so the
// averaging sees shared edges, crease-angle splitting that keeps sharp edges sharp, and flat
// shading by unsharing vertices. Meshes come in and go out in object space; angles are degrees.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "lightlab/geometry/mesh.h"

namespace lightlab {

/// The unit normal of the triangle (a, b, c): normalize((b − a) × (c − a)), so a triangle that is
/// counter-clockwise seen from the viewer faces the viewer. Returns the zero vector for a
/// degenerate triangle (collinear or coincident corners). Never throws. Inline, and always this
/// arithmetic (the cross product divided by its length): the CPU and GPU renderers and codegen
/// give the same bits through it.
inline glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f);
}

/// The face normal of triangle t of `mesh` (corners indices[3t], [3t + 1], [3t + 2]): the normal
/// interpolated shading lights each of the triangle's corners with, in the CPU renderer, the GPU
/// renderer and generated C code alike. Requires 3t + 2 < indices.size() and indices in range.
inline glm::vec3 faceNormal(const Mesh& mesh, std::size_t t) {
  const std::uint32_t* tri = &mesh.indices[3 * t];
  return faceNormal(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
}

/// How computeVertexNormals weighs each adjacent face's unit normal: equally, by the triangle's
/// area, or by the triangle's angle at the vertex (Thürmer & Wüthrich 1998; independent of how a
/// polygon is triangulated).
enum class NormalWeighting { Uniform, Area, Angle };

/// Replaces mesh.normals (resized to one per position) with, for each vertex, the normalized
/// weighted sum of the unit normals of the triangles that reference it by index. Vertices are
/// shared by index only: two vertices at one position do not see each other's faces (see
/// weldVertices). A vertex with no non-degenerate triangle gets the zero vector.
/// Throws std::invalid_argument if indices are not a multiple of 3 or out of range, or if
/// texcoords/colors are neither empty nor one per position.
void computeVertexNormals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::Angle);

/// Merges vertices whose position, texcoord and colour (those present) are identical (compared
/// with ==, so −0 equals +0), keeping the first occurrence's attributes and normal, in order of
/// first use. Triangles that collapse (two corners merged into one vertex) are dropped. If the
/// input has no normals, the result's normals are computed with computeVertexNormals (Angle).
/// Throws std::invalid_argument on an invalid mesh (as computeVertexNormals).
Mesh weldVertices(const Mesh& mesh);

/// Smooth normals that keep sharp edges: each triangle corner gets the normalized weighted sum of
/// the normals of the triangles around the same position (found by position, not by index) whose
/// face normal is within creaseDegrees of the corner's own face normal. Corners whose position,
/// texcoord, colour and resulting normal agree share one output vertex; the others are split.
/// creaseDegrees in [0, 180]: 0 gives flat normals per plane, 180 averages everything around a
/// position. The input normals are ignored. A corner of a degenerate triangle averages all
/// non-degenerate faces around its position.
/// Throws std::invalid_argument on creaseDegrees outside [0, 180] (or NaN) or an invalid mesh.
Mesh splitByCreaseAngle(const Mesh& mesh, float creaseDegrees,
                        NormalWeighting weighting = NormalWeighting::Angle);

/// Flat shading: every triangle gets its own three vertices (attributes copied) whose normal is
/// the face normal (the zero vector for a degenerate triangle).
/// Throws std::invalid_argument on an invalid mesh.
Mesh flatNormals(const Mesh& mesh);

}  // namespace lightlab
