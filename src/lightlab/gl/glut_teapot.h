// Internal: glutSolidTeapot's and glutWireTeapot's geometry exactly as freeglut 3.x generates it
// (glut_teapot.cpp), in object space: 32 patches × 8 × 8 vertices (wire: 10 × 10), unit
// normals, texcoords per patch (u, v) in [0, 1]² and two counter-clockwise triangles per grid
// square (wire: no texcoords, line strips of 10 vertices, every patch's columns then its rows).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lightlab::gl {

struct TeapotGeometry {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<std::uint32_t> indices;  ///< 3 per triangle; wire: 10 per line strip
};

/// glutSolidTeapot(scale)'s vertices (scale as freeglut takes it, converted to float), or
/// glutWireTeapot(scale)'s with `wire`.
TeapotGeometry freeglutTeapot(float scale, bool wire = false);

}  // namespace lightlab::gl
