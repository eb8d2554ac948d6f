// Mesh: an indexed triangle mesh in object space, the geometry every renderer draws. Shapes
// (shapes.h) make them, normals.h computes their normals the ways the lecture teaches, model
// import fills them from files.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace lightlab {

/// An indexed triangle mesh in object space. normals has one entry per position; texcoords and
/// colors are either empty or one per position. Counter-clockwise triangles face front.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec4> colors;
  std::vector<std::uint32_t> indices;  ///< 3 per triangle
};

}  // namespace lightlab
