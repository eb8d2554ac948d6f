// Shapes: the lecture's solids as indexed meshes in object space, with analytic normals where
// the surface is known, texture coordinates in [0, 1]², and counter-clockwise outward-facing
// triangles. Sizes and axes follow GLUT/GLU (glutSolidSphere, gluCylinder, glutSolidTeapot ...);
// makeShape() builds any of them by name, for scene files.
#pragma once

#include <cstdint>

#include <string>
#include <string_view>
#include <vector>

#include "lightlab/geometry/mesh.h"

namespace lightlab {

/// As glutSolidSphere: centred at the origin, poles on the z axis (GLUT's orientation, not +y);
/// slices around z (longitude, starting at +x, counter-clockwise seen from +z), stacks from +z to
/// −z. Normals are p / radius; texcoord s = slice / slices, t = 1 at +z to 0 at −z. The seam and
/// the poles repeat positions with different texcoords; pole rows use one triangle per slice.
/// radius > 0 (finite), slices in [3, 4096], stacks in [2, 4096]; throws std::invalid_argument.
Mesh uvSphere(float radius, int slices, int stacks);

/// A subdivided icosahedron projected onto the sphere of the given radius, centred at the origin:
/// 10·4^subdivisions + 2 shared vertices, 20·4^subdivisions triangles, normals p / radius,
/// texcoords from longitude/latitude about z (not split at the seam, so one column of triangles
/// interpolates across it). radius > 0, subdivisions in [0, 8]; throws std::invalid_argument.
Mesh icosphere(float radius, int subdivisions);

/// As glutSolidCube: an axis-aligned cube centred at the origin with edge length `size`;
/// 24 vertices (4 per face) with the face normals, each face textured [0, 1]².
/// size > 0; throws std::invalid_argument.
Mesh cube(float size);

/// As gluCylinder(radius, radius, height, slices, stacks) around the z axis from z = 0 to
/// z = height, plus (caps) flat discs at both ends with normals ∓z. Side normals are radial;
/// side texcoords s = slice / slices, t = z / height; caps map the disc into [0, 1]².
/// radius, height > 0; slices in [3, 4096]; stacks in [1, 4096]; throws std::invalid_argument.
Mesh cylinder(float radius, float height, int slices, int stacks, bool caps = true);

/// As glutSolidCone: base disc of radius `base` at z = 0 (normal −z), apex at z = height. Side
/// normals are analytic, normalize(height·cosφ, height·sinφ, base); the apex has one vertex per
/// slice with the normal of the slice's middle. base, height > 0; slices in [3, 4096];
/// stacks in [1, 4096]; throws std::invalid_argument.
Mesh cone(float base, float height, int slices, int stacks);

/// As glutSolidTorus: around the z axis, in the xy plane, centred at the origin. innerRadius is
/// the tube radius, outerRadius the distance from the centre to the tube's centre line; sides
/// subdivide the tube's cross-section, rings go around z. Normals point away from the tube's
/// centre line. 0 < innerRadius < outerRadius; sides, rings in [3, 4096];
/// throws std::invalid_argument.
Mesh torus(float innerRadius, float outerRadius, int sides, int rings);

/// A width × depth rectangle in the xz plane (y = 0), centred at the origin, facing +y, divided
/// into divisionsX × divisionsZ quads (two triangles each). Texcoord s grows with x, t grows
/// towards −z. width, depth > 0; divisions in [1, 4096]; throws std::invalid_argument.
Mesh planeGrid(float width, float depth, int divisionsX, int divisionsZ);

/// As glutSolidTeapot(size): Newell's 32 bicubic Bézier patches (teapot_data.cpp), each
/// tessellated into grid × grid quads, +y up (GLUT rotates the z-up data by −90° about x),
/// translated down by 1.5 data units and scaled by 0.5·size, so y spans [−0.75, 0.825]·size and
/// the spout points to +x. Normals are ∂p/∂u × ∂p/∂v, taken next to the point where that
/// vanishes (the lid top, the bottom centre); every patch is oriented outward. Texcoords are
/// each patch's (u, v). Triangles of zero area (collapsed at those points; at grid 1 also the
/// spout's flat quads) are left out. The teapot is not
/// closed (the lid floats above the rim; handle and spout pierce the body).
/// size > 0; grid in [1, 256]; throws std::invalid_argument.
Mesh teapot(float size, int grid);

/// The Platonic solids as freeglut draws them (glutSolidTetrahedron etc.): centred at the
/// origin, flat face normals, unshared vertices per face (a pentagon is a fan of 3 triangles),
/// texcoords (0, 0). Circumradius 1 for the tetrahedron (a vertex on +x), octahedron (vertices on
/// the axes) and icosahedron (a vertex on +x); √3 for the dodecahedron (vertices (±1, ±1, ±1)
/// among them). (The GLUT 3.7 specification gives the tetrahedron radius √3; freeglut and SGI's
/// code draw radius 1.)
Mesh tetrahedron();
Mesh octahedron();
Mesh dodecahedron();
Mesh icosahedron();

/// Every parameter any shape takes, with defaults; makeShape reads only the ones its shape uses.
struct ShapeParams {
  float radius = 1, size = 1, height = 1, innerRadius = 0.25f, outerRadius = 1, width = 2,
        depth = 2;
  int slices = 32, stacks = 16, subdivisions = 3, sides = 16, rings = 32, grid = 10,
      divisionsX = 10, divisionsZ = 10;
  bool caps = true;
};

/// The names makeShape accepts, in a fixed order: "uvSphere", "icosphere", "cube", "cylinder",
/// "cone", "torus", "planeGrid", "teapot", "tetrahedron", "octahedron", "dodecahedron",
/// "icosahedron".
std::vector<std::string> shapeNames();

/// The most vertices makeShape builds for one shape (2^22); larger tessellations are rejected.
inline constexpr std::int64_t kMaxShapeVertices = std::int64_t{1} << 22;

/// The shape called `name` (one of shapeNames(), case-sensitive) built from `params`: uvSphere
/// (radius, slices, stacks), icosphere (radius, subdivisions), cube (size), cylinder (radius,
/// height, slices, stacks, caps), cone (radius as the base, height, slices, stacks), torus
/// (innerRadius, outerRadius, sides, rings), planeGrid (width, depth, divisionsX, divisionsZ),
/// teapot (size, grid), the polyhedra (no parameters). Throws std::invalid_argument for an
/// unknown name (listing the valid ones) or for parameters the shape rejects.
Mesh makeShape(std::string_view name, const ShapeParams& params);

}  // namespace lightlab
