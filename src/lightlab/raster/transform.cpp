#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/transform.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "lightlab/raster/transform.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using VF = hn::Vec<DF>;

// glm's mat4 · vec4 for w = 1: (m0·x + m1·y) + (m2·z + m3·1), column by column (m3 · 1 is m3,
// NaN and signed zero included); mat3 · vec3: (m0·x + m1·y) + m2·z. No fused multiply-add.
void TransformKernel(const TransformParams& q, const float* positions, const float* normals,
                     std::size_t n, const TransformPlanes& out) {
  const DF df;
  const std::size_t lanes = hn::Lanes(df);
  auto set = [&](float v) { return hn::Set(df, v); };
  // Without normal planes the normals are neither read nor transformed.
  const bool withNormals = out.nx != nullptr;
  // Inlined: called, the block reloaded and broadcast the 41 matrix entries for every vector.
  auto block = [&](const float* p, const float* nrm, std::size_t at, std::size_t count)
      __attribute__((always_inline)) {
    VF x, y, z;
    hn::LoadInterleaved3(df, p, x, y, z);
    const float* m = q.modelview;
    VF e[3];
    for (int r = 0; r < 3; ++r) {
      e[r] = (set(m[r]) * x + set(m[4 + r]) * y) + (set(m[8 + r]) * z + set(m[12 + r]));
    }
    const float* pm = q.projection;
    VF clip[4];
    for (int r = 0; r < 4; ++r) {
      clip[r] =
          (set(pm[r]) * e[0] + set(pm[4 + r]) * e[1]) + (set(pm[8 + r]) * e[2] + set(pm[12 + r]));
    }
    VF nv[3] = {hn::Zero(df), hn::Zero(df), hn::Zero(df)};
    if (withNormals) {
      VF a, b, c;
      hn::LoadInterleaved3(df, nrm, a, b, c);
      const float* nm = q.normal;
      for (int r = 0; r < 3; ++r) {
        nv[r] = ((set(nm[r]) * a + set(nm[3 + r]) * b) + set(nm[6 + r]) * c) * set(q.rescale);
      }
    }
    if (withNormals && q.normalize) {
      const VF len = hn::Sqrt((nv[0] * nv[0] + nv[1] * nv[1]) + nv[2] * nv[2]);
      const auto positive = hn::Gt(len, hn::Zero(df));
      for (VF& v : nv) v = hn::IfThenElse(positive, v / len, v);
    }
    float* planes[10] = {out.ex, out.ey, out.ez, out.nx, out.ny,
                         out.nz, out.cx, out.cy, out.cz, out.cw};
    const VF values[10] = {e[0],  e[1],    e[2],    nv[0],   nv[1],
                           nv[2], clip[0], clip[1], clip[2], clip[3]};
    if (count == lanes) {
      for (int k = 0; k < 10; ++k) {
        if (planes[k] != nullptr) hn::StoreU(values[k], df, planes[k] + at);
      }
    } else {
      HWY_ALIGN float tmp[hn::MaxLanes(df)];
      for (int k = 0; k < 10; ++k) {
        if (planes[k] == nullptr) continue;
        hn::Store(values[k], df, tmp);
        std::copy_n(tmp, count, planes[k] + at);
      }
    }
  };
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) block(positions + 3 * i, normals + 3 * i, i, lanes);
  if (i < n) {  // the rest, padded with zeros
    HWY_ALIGN float p[3 * hn::MaxLanes(df)] = {}, nrm[3 * hn::MaxLanes(df)] = {};
    std::copy_n(positions + 3 * i, 3 * (n - i), p);
    if (withNormals) std::copy_n(normals + 3 * i, 3 * (n - i), nrm);
    block(p, nrm, i, n - i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(TransformKernel);

void transformVertices(const TransformParams& params, const float* positions, const float* normals,
                       std::size_t n, const TransformPlanes& out) {
  HWY_DYNAMIC_DISPATCH(TransformKernel)(params, positions, normals, n, out);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
