// The hemicube (Cohen & Greenberg 1985): form factors from a point to every element by drawing
// the scene onto the five faces of a half cube around the point's normal with our own CPU
// rasterizer (raster::Pipeline), each element in a colour of its own, and summing the delta form
// factors of the pixels each element keeps after the depth test. Radiosity's second way to its
// form factors, beside ray casting (radiosity.cpp); the two must agree (radiosity_test.cpp).
// Private to global/ (not installed).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace lightlab::global::detail {

class Hemicube {
 public:
  /// `resolution` pixels per side of the full (top) face, even, in [8, 4096].
  explicit Hemicube(int resolution);
  ~Hemicube();
  Hemicube(const Hemicube&) = delete;
  Hemicube& operator=(const Hemicube&) = delete;

  /// The elements to draw: 3 corners each (eye space), in order; kept until the next call.
  void setElements(std::span<const glm::vec3> corners);
  /// For each element e, F[e] (resized to the element count and overwritten): the form factor
  /// from a differential area at `centre` with unit normal `n` to the part of e it sees, by the
  /// hemicube's pixels between `nearPlane` and `farPlane` (distances from the centre). An
  /// element seen from behind hides what lies behind it but receives nothing (F = 0).
  void formFactors(const glm::dvec3& centre, const glm::dvec3& n, double nearPlane, double farPlane,
                   std::vector<double>& F);
  /// Σ of every pixel's delta form factor (≈ 1: the discretization's error).
  double totalDelta() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightlab::global::detail
