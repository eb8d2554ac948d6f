// The point-to-polygon form factor against closed forms (Howell's catalogue of configuration
// factors) and the area-to-area form factors it integrates to against theirs, with reciprocity.
#include "lightlab/global/form_factor.h"
#include "lightlab/global/form_factor_batch.h"

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace lightlab::global {
namespace {

constexpr double kPi = std::numbers::pi;

// Howell B-3: a differential area to a parallel rectangle a × b at height h, one corner of the
// rectangle above the area.
double cornerRectangle(double a, double b, double h) {
  const double x = a / h, y = b / h;
  return (x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
          y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y))) /
         (2 * kPi);
}

// The rectangle [x0, x1] × [y0, y1] at height h, facing down (counter-clockwise seen from below).
std::array<glm::dvec3, 4> ceilingRect(double x0, double x1, double y0, double y1, double h) {
  return {glm::dvec3(x0, y0, h), glm::dvec3(x0, y1, h), glm::dvec3(x1, y1, h),
          glm::dvec3(x1, y0, h)};
}

TEST(FormFactor, ParallelRectangleAboveACornerIsHowells) {
  const glm::dvec3 p(0.0), n(0.0, 0.0, 1.0);
  for (const auto& [a, b, h] : {std::array{1.0, 1.0, 1.0}, std::array{2.0, 0.5, 1.0},
                                std::array{0.1, 0.2, 3.0}, std::array{30.0, 40.0, 1.0}}) {
    EXPECT_NEAR(pointToPolygonFormFactor(p, n, ceilingRect(0, a, 0, b, h)),
                cornerRectangle(a, b, h), 1e-12)
        << a << " x " << b << " at " << h;
  }
  // Centred: four corner rectangles. An infinite ceiling fills the hemisphere: F → 1.
  EXPECT_NEAR(pointToPolygonFormFactor(p, n, ceilingRect(-1, 1, -1, 1, 1)),
              4 * cornerRectangle(1, 1, 1), 1e-12);
  EXPECT_NEAR(pointToPolygonFormFactor(p, n, ceilingRect(-1e6, 1e6, -1e6, 1e6, 1)), 1.0, 1e-5);
}

TEST(FormFactor, FacingAwayOrBehindIsZero) {
  const glm::dvec3 p(0.0), n(0.0, 0.0, 1.0);
  std::array<glm::dvec3, 4> up = ceilingRect(0, 1, 0, 1, 1);
  std::swap(up[1], up[3]);  // now it faces +z: the point is behind it
  EXPECT_EQ(pointToPolygonFormFactor(p, n, up), 0.0);
  // Below the tangent plane (facing the point, but under it).
  EXPECT_EQ(pointToPolygonFormFactor(p, -n, ceilingRect(0, 1, 0, 1, 1)), 0.0);
}

TEST(FormFactor, APolygonAcrossTheTangentPlaneCountsItsUpperPart) {
  // A wall x = 1 spanning z in [−1, 1], facing −x towards the point: only z ≥ 0 is seen.
  const glm::dvec3 p(0.0), n(0.0, 0.0, 1.0);
  const std::array<glm::dvec3, 4> whole{glm::dvec3(1, -1, -1), glm::dvec3(1, -1, 1),
                                        glm::dvec3(1, 1, 1), glm::dvec3(1, 1, -1)};
  const std::array<glm::dvec3, 4> upper{glm::dvec3(1, -1, 0), glm::dvec3(1, -1, 1),
                                        glm::dvec3(1, 1, 1), glm::dvec3(1, 1, 0)};
  const double f = pointToPolygonFormFactor(p, n, upper);
  EXPECT_GT(f, 0.01);
  EXPECT_NEAR(pointToPolygonFormFactor(p, n, whole), f, 1e-15);
  // The definition, F = (1/π) ∫ cos θ_p cos θ_q / r² dA, by the midpoint rule over the upper part.
  double integral = 0.0;
  const int steps = 400;
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < steps; ++j) {
      const glm::dvec3 q(1.0, -1.0 + 2.0 * (i + 0.5) / steps, (j + 0.5) / steps);
      const double r2 = glm::dot(q, q);
      integral +=
          (q.z / std::sqrt(r2)) * (q.x / std::sqrt(r2)) / r2 * (2.0 / steps) * (1.0 / steps);
    }
  }
  EXPECT_NEAR(f, integral / kPi, 1e-5);
}

// F(A_i → A_j) = (1/A_i) ∫ F(dA → A_j) dA by the midpoint rule on an n × n grid of A_i, a
// rectangle spanned by corner o and edges u, v with unit normal m.
double areaToPolygon(const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v,
                     std::span<const glm::dvec3> to, int steps) {
  const glm::dvec3 m = glm::normalize(glm::cross(u, v));
  double sum = 0.0;
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < steps; ++j) {
      const glm::dvec3 p = o + u * ((i + 0.5) / steps) + v * ((j + 0.5) / steps);
      sum += pointToPolygonFormFactor(p, m, to);
    }
  }
  return sum / (double(steps) * steps);
}

TEST(FormFactor, PerpendicularRectanglesSharingAnEdgeAreHowellsAndReciprocal) {
  // Howell C-14: rectangles at right angles with a common edge of length l, widths w1 and w2:
  // H = h / l... written with W = w1 / l, H = w2 / l.
  auto shared = [](double W, double H) {
    const double a = (1 + W * W) * (1 + H * H) / (1 + W * W + H * H);
    const double b = W * W * (1 + W * W + H * H) / ((1 + W * W) * (W * W + H * H));
    const double c = H * H * (1 + H * H + W * W) / ((1 + H * H) * (H * H + W * W));
    return (W * std::atan(1 / W) + H * std::atan(1 / H) -
            std::sqrt(H * H + W * W) * std::atan(1 / std::sqrt(H * H + W * W)) +
            0.25 * std::log(a * std::pow(b, W * W) * std::pow(c, H * H))) /
           (kPi * W);
  };
  // The floor [0, w1] × [0, l] in z = 0 (normal +z) and the wall x = 0, [0, l] in y, [0, w2] in
  // z, facing +x: counter-clockwise seen from +x.
  const double l = 1.0, w1 = 1.0, w2 = 2.0;
  const std::array<glm::dvec3, 4> wall{glm::dvec3(0, 0, 0), glm::dvec3(0, l, 0),
                                       glm::dvec3(0, l, w2), glm::dvec3(0, 0, w2)};
  const std::array<glm::dvec3, 4> floor{glm::dvec3(0, 0, 0), glm::dvec3(w1, 0, 0),
                                        glm::dvec3(w1, l, 0), glm::dvec3(0, l, 0)};
  const double f12 =
      areaToPolygon(glm::dvec3(0), glm::dvec3(w1, 0, 0), glm::dvec3(0, l, 0), wall, 200);
  const double f21 =
      areaToPolygon(glm::dvec3(0), glm::dvec3(0, l, 0), glm::dvec3(0, 0, w2), floor, 200);
  EXPECT_NEAR(f12, shared(w1 / l, w2 / l), 2e-3);
  EXPECT_NEAR(f21, shared(w2 / l, w1 / l), 2e-3);
  EXPECT_NEAR(w1 * l * f12, w2 * l * f21, 2e-3);  // reciprocity: A1 F12 = A2 F21
}

// A disc of radius r at height h above the origin, facing down, as a fan of `sides` triangles
// (the form factor of unoccluded polygons adds up; a 1024-gon's area is the disc's within 7e-6).
double pointToCeilingDisc(const glm::dvec3& p, const glm::dvec3& n, double r, double h,
                          int sides = 1024) {
  double f = 0.0;
  const glm::dvec3 c(0.0, 0.0, h);
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * kPi * k / sides, a1 = 2 * kPi * (k + 1) / sides;
    // Clockwise seen from above: counter-clockwise seen from below, where it faces.
    const std::array<glm::dvec3, 3> tri{c, glm::dvec3(r * std::cos(a1), r * std::sin(a1), h),
                                        glm::dvec3(r * std::cos(a0), r * std::sin(a0), h)};
    f += pointToPolygonFormFactor(p, n, tri);
  }
  return f;
}

TEST(FormFactor, ParallelCoaxialDiscsAreHowellsAndReciprocal) {
  // Howell B-13: a differential area to a parallel coaxial disc, F = r^2 / (r^2 + h^2).
  const glm::dvec3 up(0.0, 0.0, 1.0);
  for (const auto& [r, h] : {std::array{1.0, 1.0}, std::array{0.2, 3.0}, std::array{5.0, 0.5}}) {
    EXPECT_NEAR(pointToCeilingDisc(glm::dvec3(0.0), up, r, h), r * r / (r * r + h * h), 2e-5)
        << "r " << r << " h " << h;
  }
  // Howell C-41: disc r1 to a parallel coaxial disc r2 at distance h, with R = r / h,
  // X = 1 + (1 + R2^2) / R1^2: F12 = (X - sqrt(X^2 - 4 (R2 / R1)^2)) / 2.
  auto howell = [](double r1, double r2, double h) {
    const double R1 = r1 / h, R2 = r2 / h, X = 1 + (1 + R2 * R2) / (R1 * R1);
    return (X - std::sqrt(X * X - 4 * (R2 / R1) * (R2 / R1))) / 2;
  };
  // F(A1 -> A2) = (1/A1) ∫ F(dA -> A2) dA: the midpoint rule on rings of equal area.
  auto discToDisc = [](double r1, double r2, double h) {
    const int rings = 48, spokes = 48;
    double sum = 0.0;
    for (int i = 0; i < rings; ++i) {
      const double rho = r1 * std::sqrt((i + 0.5) / rings);
      for (int j = 0; j < spokes; ++j) {
        const double a = 2 * kPi * (j + 0.5) / spokes;
        sum += pointToCeilingDisc(glm::dvec3(rho * std::cos(a), rho * std::sin(a), 0.0),
                                  glm::dvec3(0.0, 0.0, 1.0), r2, h, 256);
      }
    }
    return sum / (rings * spokes);
  };
  const double r1 = 1.0, r2 = 2.0, h = 1.5;
  const double f12 = discToDisc(r1, r2, h), f21 = discToDisc(r2, r1, h);  // mirrored: the same
  EXPECT_NEAR(f12, howell(r1, r2, h), 1e-3);
  EXPECT_NEAR(f21, howell(r2, r1, h), 1e-3);
  EXPECT_NEAR(r1 * r1 * f12, r2 * r2 * f21, 2e-3);  // reciprocity: A1 F12 = A2 F21
  EXPECT_GT(f12, 0.5);  // a real configuration: the larger disc takes most of the smaller's light
}

// The SIMD form factors of a shot (one lane per receiver) are pointToPolygonFormFactor's, for
// receivers all round a triangle: in front and behind, above and below its plane, facing every
// way; −1 exactly where the receiver's tangent plane cuts the triangle.
TEST(FormFactor, ManyReceiversAtOnceAreThePointToPolygonFormFactor) {
  const std::array<glm::dvec3, 3> triangle{glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 0.2),
                                           glm::dvec3(0.3, 1.1, 1)};
  const glm::dvec3 front = glm::cross(triangle[1] - triangle[0], triangle[2] - triangle[0]);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const std::size_t count = 1001;
  std::vector<double> x, y, z, nx, ny, nz;
  for (std::size_t i = 0; i < count + detail::kFormFactorPadding; ++i) {
    const glm::dvec3 p(u(rng), u(rng), u(rng));
    const glm::dvec3 n = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + glm::dvec3(1e-9));
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
    nx.push_back(n.x);
    ny.push_back(n.y);
    nz.push_back(n.z);
  }
  std::vector<double> F(count + detail::kFormFactorPadding);
  detail::triangleFormFactors({x.data(), y.data(), z.data(), nx.data(), ny.data(), nz.data()},
                              count, triangle, front, F.data());
  int clipped = 0, seen = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec3 p(x[i], y[i], z[i]), n(nx[i], ny[i], nz[i]);
    const double exact = pointToPolygonFormFactor(p, n, triangle);
    int above = 0;
    for (const glm::dvec3& c : triangle) above += glm::dot(n, c - p) >= 0.0 ? 1 : 0;
    const bool inFront = glm::dot(front, p - triangle[0]) > 0.0;
    if (inFront && above > 0 && above < 3) {
      EXPECT_EQ(F[i], -1.0) << i;
      ++clipped;
    } else {
      EXPECT_NEAR(F[i], exact, 1e-14) << i;
      seen += exact > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(clipped, 50);
  EXPECT_GT(seen, 50);
}

}  // namespace
}  // namespace lightlab::global
