#include "lightlab/raster/triangles.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

#include "lightlab/raster/x86.h"

namespace lightlab::raster {

template <bool kSmooth>
std::size_t TriangleRasterizer::queueSmallRun(SmallQueue& q, const std::vector<std::uint32_t>& bin,
                                              std::size_t b, std::uint32_t stateIndex,
                                              const PipelineState& s, int x0, int y0, int x1,
                                              int y1, std::size_t& count) {
  const std::uint32_t* const entries = bin.data();
  const std::size_t size = bin.size();
  const Triangle* const tris = triangles;
  const RasterVertex* const rv = rasterVertices;
  const Vertex* const stored = vertexPool;
  if (q.n != 0 && (q.smooth != kSmooth || q.fog != s.fog)) count += drawSmall(q);
  q.smooth = kSmooth;
  q.fog = s.fog;
  const bool fogged = s.fog.has_value();
  std::size_t n = q.n;
  detail::SmallBatch& d = q.batch;
  const bool lessWrite = s.depthTest && s.depthFunc == DepthFunc::Less && s.depthMask;
  constexpr std::uint32_t kRunBits = Triangle::kStateMask | Triangle::kHasMask;
  const x86::RectTest rect(x0, y0, x1, y1);
  for (; b < size; ++b) {
    const std::uint32_t entry = entries[b];
    if (Kind(entry >> kKindShift) != kTriangle) break;
    const Triangle& t = tris[entry & kIndexMask];
    if ((t.bits & kRunBits) != (stateIndex | Triangle::kHasMask)) break;
    if (b + 8 < size) prefetchTriangle(entries[b + 8]);
    // (minX, minY, maxX, maxY) against the rectangle at once.
    static_assert(offsetof(FixedTriangle, minY) == offsetof(FixedTriangle, minX) + 4 &&
                  offsetof(FixedTriangle, maxX) == offsetof(FixedTriangle, minX) + 8 &&
                  offsetof(FixedTriangle, maxY) == offsetof(FixedTriangle, minX) + 12);
    const bool inside = rect.inside(&t.fixed.minX);
    const std::uint32_t mask = inside ? t.mask() : clipMask(t.fixed, t.mask(), x0, y0, x1, y1);
    if (mask == 0) continue;
    // Whole 16-byte pieces of the triangle's and its vertices' records (SmallBatch's layout).
    const std::size_t i = 4 * n;
    std::memcpy(d.edges[0] + i, &t.fixed, 16);
    std::memcpy(d.edges[1] + i, t.fixed.y + 1, 16);
    const std::int32_t rest[4] = {std::int32_t(t.fixed.area2), std::int32_t(mask),
                                  kSmooth ? 0 : std::int32_t(flatWordOf(t, s)), 0};
    std::memcpy(d.rest + i, rest, 16);
    for (int k = 0; k < 3; ++k) std::memcpy(d.vertex[k][0] + i, &rv[t.v[k]], 16);
    if constexpr (kSmooth) {
      if (fogged) {
        for (int k = 0; k < 3; ++k) d.fogZ[k][n] = stored[t.v[k]].pEye.z;
      }
      if (!t.backFacing()) {
        for (int k = 0; k < 3; ++k) std::memcpy(d.vertex[k][1] + i, &rv[t.v[k]].front, 16);
      } else {
        for (int k = 0; k < 3; ++k) std::memcpy(d.vertex[k][1] + i, &stored[t.v[k]].back, 16);
      }
    }
    q.state[n] = &s;
    q.lessWrite[n] = lessWrite;
    if (++n == detail::kSmallBatch) {
      q.n = n;
      count += drawSmall(q);
      n = 0;
    }
  }
  q.n = n;
  return b;
}
template std::size_t TriangleRasterizer::queueSmallRun<true>(SmallQueue&,
                                                             const std::vector<std::uint32_t>&,
                                                             std::size_t, std::uint32_t,
                                                             const PipelineState&, int, int, int,
                                                             int, std::size_t&);
template std::size_t TriangleRasterizer::queueSmallRun<false>(SmallQueue&,
                                                              const std::vector<std::uint32_t>&,
                                                              std::size_t, std::uint32_t,
                                                              const PipelineState&, int, int, int,
                                                              int, std::size_t&);

std::size_t TriangleRasterizer::drawSmall(SmallQueue& q) {
  const std::size_t n = q.n;
  q.n = 0;
  if (q.fog) {
    detail::SmallFog fog{FogConstants(*q.fog), {q.fog->color.r, q.fog->color.g, q.fog->color.b}};
    detail::shadeSmall(q.batch, n, q.smooth, q.shaded, &fog);
  } else {
    detail::shadeSmall(q.batch, n, q.smooth, q.shaded);
  }
  // Locals only in the loops (a store to the buffers could alias anything else as far as the
  // compiler knows).
  auto* const color = reinterpret_cast<std::uint32_t*>(fb.color.data());
  float* const depth = fb.depth.data();
  const auto width = std::size_t(fb.width);
  // Mask bit b is pixel corner + offset[b].
  std::uint32_t offset[detail::kSmallPixels];
  for (std::size_t b = 0; b < detail::kSmallPixels; ++b) {
    offset[b] = std::uint32_t((b >> 2) * width + (b & 3));
  }
  // Triangle i's k-th pixel (by mask bit) is shaded value i + k·kSmallBatch: the pixels drawn
  // are counted from where the pointer ends (std::popcount is a library call on baseline
  // x86-64).
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto mask = std::uint32_t(q.batch.rest[4 * i + 1]);
    const std::size_t corner =
        std::size_t(q.batch.edges[1][4 * i + 3]) * width + std::size_t(q.batch.edges[1][4 * i + 2]);
    float* const depthAt = depth + corner;
    std::uint32_t* const colorAt = color + corner;
    const float* const z0 = q.shaded.depth + i;
    const float* z = z0;
    const std::uint32_t* word = q.shaded.word + i;
    if (q.lessWrite[i]) {
      // The usual depth state, GL_LESS with depth writes: its test inline.
      for (std::uint32_t bits = mask; bits != 0;
           bits &= bits - 1, z += detail::kSmallBatch, word += detail::kSmallBatch) {
        const std::uint32_t o = offset[unsigned(std::countr_zero(bits))];
        if (*z < depthAt[o]) depthAt[o] = *z, colorAt[o] = *word;
      }
    } else {
      const PipelineState& s = *q.state[i];
      for (std::uint32_t bits = mask; bits != 0;
           bits &= bits - 1, z += detail::kSmallBatch, word += detail::kSmallBatch) {
        const std::size_t p = corner + offset[unsigned(std::countr_zero(bits))];
        if (depthTest(s, p, *z)) color[p] = *word;
      }
    }
    count += std::size_t(z - z0) / detail::kSmallBatch;
  }
  return count;
}

detail::SmoothColors TriangleRasterizer::smoothColorsOf(const Triangle& t, bool colorSum) const {
  float a[3][detail::SmoothColors::kMaxChannels];  // per vertex: primary RGBA, secondary RGB
  double invW[3];
  glm::vec2 w[3];
  bool secondary = false;
  for (int k = 0; k < 3; ++k) {
    const Vertex& u = vertexPool[t.v[k]];
    const glm::vec4& p = primaryOf(t, t.v[k]);
    a[k][0] = p.r, a[k][1] = p.g, a[k][2] = p.b, a[k][3] = p.a;
    if (colorSum) {  // (without the colour sum the secondary colours are not read)
      const glm::vec3& q = t.backFacing() ? u.backSecondary : u.frontSecondary;
      a[k][4] = q.r, a[k][5] = q.g, a[k][6] = q.b;
      secondary = secondary || q != glm::vec3(0.0f);
    }
    invW[k] = rasterVertices[t.v[k]].invW;
    w[k] = glm::vec2(rasterVertices[t.v[k]].window);
  }
  detail::SmoothColors sc;
  // A secondary colour that is zero at every vertex adds exactly zero (up to the sign of a zero
  // primary channel, which the 8-bit conversion does not see): it is left out.
  sc.channels = colorSum && secondary ? 7 : 4;
  sc.perspective = !(invW[0] == invW[1] && invW[1] == invW[2]);
  if (!sc.perspective) {
    // Affine: from the pixel origin, with llvmpipe's float gradients relative to vertex 0 (its
    // rounding decides exact ties such as 127.5).
    const float dx01 = w[0].x - w[1].x, dy01 = w[0].y - w[1].y;
    const float dx20 = w[2].x - w[0].x, dy20 = w[2].y - w[0].y;
    const float oneOverArea = 1.0f / (dx01 * dy20 - dx20 * dy01);
    const double ox = 0.5 - double(w[0].x), oy = 0.5 - double(w[0].y);
    for (int c = 0; c < sc.channels; ++c) {
      const float da01 = a[0][c] - a[1][c], da20 = a[2][c] - a[0][c];
      const float dadx = (da01 * dy20 - dy01 * da20) * oneOverArea;
      const float dady = (da20 * dx01 - dx20 * da01) * oneOverArea;
      sc.dx[c] = dadx;
      sc.dy[c] = dady;
      sc.c[c] = float(double(a[0][c]) + double(dadx) * ox + double(dady) * oy);
      sc.base[c] = a[0][c];
    }
    return sc;
  }
  // Perspective (GL 2.1 eq. 3.6): c = a0 + Σ_{k=1,2} (a_k − a0)·invW_k·λ_k / Σ_k invW_k·λ_k,
  // the barycentrics λ_k of the unsnapped window positions in double, from the triangle's
  // corner pixel.
  sc.refX = t.fixed.minX;
  sc.refY = t.fixed.minY;
  const double cx = double(sc.refX) + 0.5, cy = double(sc.refY) + 0.5;
  const double x0 = w[0].x, y0 = w[0].y, x1 = w[1].x, y1 = w[1].y, x2 = w[2].x, y2 = w[2].y;
  const double inv = 1.0 / ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0));
  // λ_k's change per pixel right (gx) and up (gy), and its value at the reference pixel, each
  // times invW_k.
  const double gx[3] = {(y1 - y2) * inv * invW[0], (y2 - y0) * inv * invW[1],
                        (y0 - y1) * inv * invW[2]};
  const double gy[3] = {(x2 - x1) * inv * invW[0], (x0 - x2) * inv * invW[1],
                        (x1 - x0) * inv * invW[2]};
  const double at[3] = {((x1 - cx) * (y2 - cy) - (x2 - cx) * (y1 - cy)) * inv * invW[0],
                        ((x2 - cx) * (y0 - cy) - (x0 - cx) * (y2 - cy)) * inv * invW[1],
                        ((x0 - cx) * (y1 - cy) - (x1 - cx) * (y0 - cy)) * inv * invW[2]};
  for (int c = 0; c < sc.channels; ++c) {
    const double d1 = double(a[1][c]) - double(a[0][c]);
    const double d2 = double(a[2][c]) - double(a[0][c]);
    sc.dx[c] = float(d1 * gx[1] + d2 * gx[2]);
    sc.dy[c] = float(d1 * gy[1] + d2 * gy[2]);
    sc.c[c] = float(d1 * at[1] + d2 * at[2]);
    sc.base[c] = a[0][c];
  }
  sc.ddx = float(gx[0] + gx[1] + gx[2]);
  sc.ddy = float(gy[0] + gy[1] + gy[2]);
  sc.dc = float(at[0] + at[1] + at[2]);
  return sc;
}

std::size_t TriangleRasterizer::rasterizeSpans(const Triangle& t, const PipelineState& s, int x0,
                                               int y0, int x1, int y1) {
  detail::SpanJob j;
  // Fog interpolates its coordinate with the perspective weights.
  spanCoverage(t, s, x0, y0, x1, y1, s.fog.has_value(), j);
  j.flat = s.shadeMode == ShadeMode::Flat;
  if (!s.ops.none()) j.ops = &s.ops;
  if (j.flat) {
    j.flatColor = flatWordOf(t, s);
  } else {
    j.colors = smoothColorsOf(t, s.colorSum);
  }
  if (!s.fog) return detail::rasterizeSpan(j);
  const FogConstants fog(*s.fog);
  j.fog = &fog;
  for (int k = 0; k < 3; ++k) {
    j.fogZ[k] = vertexPool[t.v[k]].pEye.z;
    j.fogColor[k] = s.fog->color[k];
  }
  if (j.flat) {  // the reference path's colour sum of the provoking vertex's colours
    const Vertex& provoking = vertexPool[t.provoking()];
    const glm::vec4& primary = primaryOf(t, t.provoking());
    const glm::vec3& secondary =
        t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
    const glm::vec4 sum = s.colorSum ? primary + glm::vec4(secondary, 0.0f) : primary;
    for (int k = 0; k < 4; ++k) j.flatSum[k] = sum[k];
  }
  return detail::rasterizeSpan(j);
}

std::size_t TriangleRasterizer::rasterizeTriangle(const Triangle& t, const PipelineState& s, int x0,
                                                  int y0, int x1, int y1) {
  // Small bounds (up to four pixels wide): the narrow path draws from the coverage mask, with
  // the small-triangle batches' operations.
  if (t.hasMask()) return rasterizeNarrow(t, s, x0, y0, x1, y1);
  if (simd && s.shadeMode != ShadeMode::PerPixel && !s.texture && spanWrites(s) &&
      std::min(x1, t.fixed.maxX) - std::max(x0, t.fixed.minX) >= kSpanMinWidth) {
    return rasterizeSpans(t, s, x0, y0, x1, y1);
  }
  if (t.fixed.maxX - t.fixed.minX < kSpanMinWidth) return rasterizeNarrow(t, s, x0, y0, x1, y1);
  std::size_t count = 0;
  const Vertex& provoking = vertexPool[t.provoking()];
  const glm::vec4& flatPrimary = primaryOf(t, t.provoking());
  const glm::vec3& flatSecondary =
      t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
  const bool smooth = s.shadeMode != ShadeMode::Flat;
  // The planes are set up at the first covered row: many small triangles cover no pixel centre.
  bool ready = false;
  DepthPlane depth;
  detail::SmoothColors colors;
  glm::vec3 plane[3];  // texture and fog coordinates interpolate with the perspective weights
  const float invW[3] = {rasterVertices[t.v[0]].invW, rasterVertices[t.v[1]].invW,
                         rasterVertices[t.v[2]].invW};
  const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
  const bool lod = s.texture && s.texture->needsLod();
  TexCoordField field;  // set up with the planes when lod (read only then)
  const PolygonStipple* const stipple = s.polygonStipple.get();
  forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
    if (!ready) {
      ready = true;
      depth = depthPlaneOf(t);
      if (smooth) colors = smoothColorsOf(t, s.colorSum);
      if (s.texture || s.fog) planesOf(t, plane);
      if (lod) field = texCoordFieldOf(plane, invW, v);
    }
    count += std::size_t(last - first + 1);
    const std::size_t row = std::size_t(y) * std::size_t(fb.width);
    for (int x = first; x <= last; ++x) {
      // (Stippled triangles take this path: spanWrites.)
      if (stipple != nullptr && !stippleCovers(*stipple, x, y)) continue;
      const std::size_t p = row + std::size_t(x);
      const float z = depthAt(depth, x, y);
      if (!depthTest(s, p, z)) continue;
      glm::vec4 primary = flatPrimary;
      glm::vec3 secondary = flatSecondary;
      if (smooth) {
        float c[detail::SmoothColors::kMaxChannels] = {};
        colors.at(x - colors.refX, y - colors.refY, c);
        primary = {c[0], c[1], c[2], c[3]};
        secondary = colors.channels > 4 ? glm::vec3(c[4], c[5], c[6]) : glm::vec3(0.0f);
      }
      glm::vec2 st(0.0f);
      float fog = 1.0f;
      if (s.texture || s.fog) {
        const Weights w = weightsAt(plane, invW, x, y);
        if (s.texture) st = interp<3>(v, w.b, &Vertex::st);
        if (s.fog) fog = fogFactor(*s.fog, fogCoordinate<3>(v, w.b));
      }
      writeColor(s, p, z, primary, secondary, st, fog, lod ? &field : nullptr);
    }
  });
  return count;
}

std::size_t TriangleRasterizer::rasterizeNarrow(const Triangle& t, const PipelineState& s, int x0,
                                                int y0, int x1, int y1) {
  if (s.polygonStipple) [[unlikely]]
    return rasterizeNarrowPixels<true>(t, s, x0, y0, x1, y1);
  return rasterizeNarrowPixels<false>(t, s, x0, y0, x1, y1);
}

template <bool kStipple>
std::size_t TriangleRasterizer::rasterizeNarrowPixels(const Triangle& t, const PipelineState& s,
                                                      int x0, int y0, int x1, int y1) {
  std::size_t count = 0;
  const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
  const RasterVertex* r[3] = {&rasterVertices[t.v[0]], &rasterVertices[t.v[1]],
                              &rasterVertices[t.v[2]]};
  const float z[3] = {r[0]->window.z, r[1]->window.z, r[2]->window.z};
  const float invW[3] = {r[0]->invW, r[1]->invW, r[2]->invW};
  // The primary colours of the side shown.
  const glm::vec4* primaries[3];
  for (int k = 0; k < 3; ++k) primaries[k] = &primaryOf(t, t.v[k]);
  const Vertex& provoking = vertexPool[t.provoking()];
  const glm::vec4& flatPrimary = primaryOf(t, t.provoking());
  const glm::vec3& flatSecondary =
      t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
  // Flat colours need no weights, unless a texture is sampled or fog interpolates.
  const bool smooth = s.shadeMode == ShadeMode::Smooth;
  const bool weighted = smooth || s.texture || s.fog;
  const bool plainColor = !s.texture && !s.fog && plainWrite(s);
  // Set up at the first covered pixel: in a dense mesh many triangles cover none of a tile's.
  bool ready = false;
  float invArea2 = 0.0f;
  glm::vec3 plane[3];
  bool zeroSecondary = false;
  glm::u8vec4 flatBytes(0);  // flat, untextured and unmasked: every pixel's bytes
  const bool lod = s.texture && s.texture->needsLod();
  TexCoordField field;  // set up with the planes when lod (read only then)
  auto secondaryOf = [&](const Vertex& u) -> const glm::vec3& {
    return t.backFacing() ? u.backSecondary : u.frontSecondary;
  };
  auto pixel = [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
    if (!ready) {
      ready = true;
      invArea2 = 1.0f / float(t.fixed.area2);
      if (weighted) edgePlanesOf(t, plane);
      if (lod) field = texCoordFieldOf(plane, invW, v);
      // A secondary colour zero at every vertex interpolates to zero: it is not
      // interpolated.
      zeroSecondary = smooth && (!s.colorSum || (secondaryOf(*v[0]) == glm::vec3(0.0f) &&
                                                 secondaryOf(*v[1]) == glm::vec3(0.0f) &&
                                                 secondaryOf(*v[2]) == glm::vec3(0.0f)));
      if (!smooth && plainColor) flatBytes = colorBytes(s, flatPrimary, flatSecondary);
    }
    ++count;
    if constexpr (kStipple) {
      if (!stippleCovers(*s.polygonStipple, x, y)) return;
    }
    const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
    const float depth = (float(e0) * z[0] + float(e1) * z[1] + float(e2) * z[2]) * invArea2;
    if (!depthTest(s, p, depth)) return;
    const Weights w = weighted ? weightsAt(plane, invW, x, y) : Weights{};
    if (!smooth) {
      if (plainColor) {
        fb.color[p] = flatBytes;
      } else {
        shadeColor<3>(s, p, depth, v, w.b, flatPrimary, flatSecondary, t.backFacing(),
                      lod ? &field : nullptr);
      }
      return;
    }
    if (plainColor && zeroSecondary) {  // the common case: four channels at once
      fb.color[p] = interpBytes(primaries, w.b);
      return;
    }
    const glm::vec4 primary =
        t.backFacing() ? interp<3>(v, w.b, &Vertex::back) : interp<3>(r, w.b, &RasterVertex::front);
    const glm::vec3 secondary = zeroSecondary    ? glm::vec3(0.0f)
                                : t.backFacing() ? interp<3>(v, w.b, &Vertex::backSecondary)
                                                 : interp<3>(v, w.b, &Vertex::frontSecondary);
    if (plainColor) {  // writeColor's common case, inline
      fb.color[p] = colorBytes(s, primary, secondary);
      return;
    }
    writeColor(s, p, depth, primary, secondary,
               s.texture ? interp<3>(v, w.b, &Vertex::st) : glm::vec2(0.0f),
               s.fog ? fogFactor(*s.fog, fogCoordinate<3>(v, w.b)) : 1.0f, lod ? &field : nullptr);
  };
  // Staging found the coverage of a triangle with small bounds.
  if (t.hasMask()) {
    forEachMaskedPixel(t.fixed, t.mask(), x0, y0, x1, y1, pixel);
  } else {
    forEachCoveredPixelNarrow(t.fixed, x0, y0, x1, y1, pixel);
  }
  return count;
}

}  // namespace lightlab::raster
