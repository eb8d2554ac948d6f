#include "lightlab/raster/polygon.h"

#include <algorithm>
#include <cmath>

#include "lightlab/raster/pipeline.h"

namespace lightlab::raster {

double polygonOffsetUnitScale(int depthBits) {
  // u_format.h's util_get_depth_format_mrd: an unsigned normalized depth channel of b bits
  // resolves 1/(2^b − 1); without a depth buffer, D24's.
  const int bits = depthBits > 0 && depthBits <= 32 ? depthBits : 24;
  const double mrd = 1.0 / double((std::uint64_t{1} << bits) - 1);
  return mrd * 2.0;
}

namespace {

// Gallium's viewport transform (draw and llvmpipe: x·(1/w)·scale + translate), in float.
glm::vec3 gallivmWindow(const PipelineState& s, const glm::vec4& c) {
  const float n = std::clamp(s.depthNear, 0.0f, 1.0f), f = std::clamp(s.depthFar, 0.0f, 1.0f);
  const float invW = 1.0f / c.w;
  const float sx = float(s.viewport.width) * 0.5f, sy = float(s.viewport.height) * 0.5f;
  return {c.x * invW * sx + (float(s.viewport.x) + sx),
          c.y * invW * sy + (float(s.viewport.y) + sy),
          c.z * invW * ((f - n) * 0.5f) + (f + n) * 0.5f};
}

}  // namespace

float polygonOffsetDepth(const PipelineState& s, const PolygonOffset& o, const glm::vec4& c0,
                         const glm::vec4& c1, const glm::vec4& c2, bool drawModule) {
  float slope = 0.0f;
  if (drawModule && c0.w > 0.0f && c1.w > 0.0f && c2.w > 0.0f) {
    const glm::vec3 v0 = gallivmWindow(s, c0), v1 = gallivmWindow(s, c1), v2 = gallivmWindow(s, c2);
    const float ex = v0.x - v2.x, ey = v0.y - v2.y, ez = v0.z - v2.z;
    const float fx = v1.x - v2.x, fy = v1.y - v2.y, fz = v1.z - v2.z;
    const float invDet = 1.0f / (ex * fy - ey * fx);
    const float a = ey * fz - ez * fy, b = ez * fx - ex * fz;
    const float dzdx = std::abs(a * invDet), dzdy = std::abs(b * invDet);
    slope = dzdx > dzdy ? dzdx : dzdy;  // MAX2
  } else if (c0.w > 0.0f && c1.w > 0.0f && c2.w > 0.0f) {
    // lp_state_setup.c's lp_do_offset_tri: d01 = p0 − p1, d20 = p2 − p0, 1/area, then
    // (∂z/∂x, ∂z/∂y) = |cross(d20, d01).xy| / area.
    const glm::vec3 p0 = gallivmWindow(s, c0), p1 = gallivmWindow(s, c1), p2 = gallivmWindow(s, c2);
    const glm::vec3 d01 = p0 - p1, d20 = p2 - p0;
    const float ooa = 1.0f / (d01.x * d20.y - d01.y * d20.x);
    const float dzdx = std::abs((d20.z * d01.y - d20.y * d01.z) * ooa);
    const float dzdy = std::abs((d20.x * d01.z - d20.z * d01.x) * ooa);
    slope = dzdx > dzdy || std::isnan(dzdx) ? dzdx : dzdy;
  } else {
    // The plane z_c = α·x_c + β·y_c + γ·w_c through the three (Cramer's rule): z_ndc is then
    // α·x_ndc + β·y_ndc + γ wherever the triangle is visible, whatever its w.
    const glm::dvec4 a(c0), b(c1), c(c2);
    auto det3 = [](glm::dvec3 u, glm::dvec3 v, glm::dvec3 w) {
      return u.x * (v.y * w.z - v.z * w.y) - u.y * (v.x * w.z - v.z * w.x) +
             u.z * (v.x * w.y - v.y * w.x);
    };
    const glm::dvec3 x(a.x, b.x, c.x), y(a.y, b.y, c.y), w(a.w, b.w, c.w), z(a.z, b.z, c.z);
    const double d = det3(x, y, w);
    if (d != 0.0) {
      const double alpha = det3(z, y, w) / d, beta = det3(x, z, w) / d;
      const double span =
          double(std::clamp(s.depthFar, 0.0f, 1.0f)) - double(std::clamp(s.depthNear, 0.0f, 1.0f));
      // window z = span·(z_ndc + 1)/2, window x = width·(x_ndc + 1)/2 + x0.
      const double dzdx = std::abs(alpha * span / double(s.viewport.width));
      const double dzdy = std::abs(beta * span / double(s.viewport.height));
      slope = float(std::max(dzdx, dzdy));
    }
  }
  if (!std::isfinite(slope)) slope = 0.0f;
  return o.units + slope * o.factor;
}

void offsetClipDepth(const PipelineState& s, glm::vec4& c, float dz) {
  const float n = std::clamp(s.depthNear, 0.0f, 1.0f), f = std::clamp(s.depthFar, 0.0f, 1.0f);
  if (f == n || !(c.w > 0.0f) || dz == 0.0f) return;
  // The vertex stage's window z, n + (f − n)·(z/w·½ + ½), moved and clamped, then back to clip z.
  const float z = n + (f - n) * (c.z / c.w * 0.5f + 0.5f);
  const float moved = std::clamp(z + dz, 0.0f, 1.0f);
  c.z = ((moved - n) / (f - n) * 2.0f - 1.0f) * c.w;
}

}  // namespace lightlab::raster
