#include "lightlab/global/form_factor.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace lightlab::global {

namespace {

constexpr std::size_t kMaxVertices = 8;

// Sutherland–Hodgman against the plane n·(x − p) ≥ 0: the polygon's part above p's tangent
// plane (one plane adds at most one vertex).
std::size_t clipToHemisphere(const glm::dvec3& p, const glm::dvec3& n,
                             std::span<const glm::dvec3> in,
                             std::array<glm::dvec3, kMaxVertices + 1>& out) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const glm::dvec3& a = in[i];
    const glm::dvec3& b = in[(i + 1) % in.size()];
    const double da = glm::dot(n, a - p), db = glm::dot(n, b - p);
    if (da >= 0.0) out[count++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out[count++] = a + (b - a) * (da / (da - db));
  }
  return count;
}

}  // namespace

double pointToPolygonFormFactor(const glm::dvec3& p, const glm::dvec3& n,
                                std::span<const glm::dvec3> vertices) {
  if (vertices.size() < 3 || vertices.size() > kMaxVertices) {
    throw std::invalid_argument("pointToPolygonFormFactor: expected 3 to 8 vertices");
  }
  // The polygon's front: the normal of its counter-clockwise winding (Newell's method).
  glm::dvec3 front(0.0);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    front += glm::cross(vertices[i], vertices[(i + 1) % vertices.size()]);
  }
  if (glm::dot(front, p - vertices[0]) <= 0.0) return 0.0;  // behind it: it radiates away

  std::array<glm::dvec3, kMaxVertices + 1> clipped;
  const std::size_t count = clipToHemisphere(p, n, vertices, clipped);
  if (count < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const glm::dvec3 a = clipped[k] - p, b = clipped[(k + 1) % count] - p;
    const glm::dvec3 c = glm::cross(a, b);
    const double length = glm::length(c);
    if (length <= 0.0) continue;  // an edge through p, or collinear with it: no solid angle
    const double gamma = std::atan2(length, glm::dot(a, b));
    sum += gamma * glm::dot(n, c) / length;
  }
  // The sign follows the winding as seen from p; the magnitude is the form factor.
  return std::abs(sum) / (2.0 * std::numbers::pi);
}

}  // namespace lightlab::global
