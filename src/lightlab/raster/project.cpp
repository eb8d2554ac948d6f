#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/project.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "lightlab/raster/project.h"
#include "lightlab/raster/setup.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

// Every operation is the scalar project()'s, in its order (no fused multiply-add): the results
// are the same bits.
void ProjectKernel(const ProjectParams& q, const ProjectPlanes& p, std::size_t count) {
  const DF df;
  const DI di;
  const std::size_t lanes = hn::Lanes(df);
  const VF zero = hn::Zero(df), half = hn::Set(df, 0.5f), guard = hn::Set(df, q.guardBand);
  auto bit = [&](const MF& m, std::uint8_t b) {
    return hn::IfThenElseZero(hn::RebindMask(di, m), hn::Set(di, b));
  };
  for (std::size_t i = 0; i < count; i += lanes) {
    const VF x = hn::LoadU(df, p.cx + i), y = hn::LoadU(df, p.cy + i);
    const VF z = hn::LoadU(df, p.cz + i), w = hn::LoadU(df, p.cw + i);
    const MF finite = hn::And(hn::And(hn::IsFinite(x), hn::IsFinite(y)),
                              hn::And(hn::IsFinite(z), hn::IsFinite(w)));
    const VF gw = guard * w;
    VI code =
        hn::Or(hn::Or(bit(z + w < zero, q.outsideBits[0]), bit(w - z < zero, q.outsideBits[1])),
               hn::Or(bit(gw - x < zero, q.outsideBits[2]), bit(gw + x < zero, q.outsideBits[3])));
    code = hn::Or(
        code, hn::Or(bit(gw - y < zero, q.outsideBits[4]), bit(gw + y < zero, q.outsideBits[5])));
    const MF inside = hn::And(finite, hn::RebindMask(df, hn::Eq(code, hn::Zero(di))));
    // The viewport transform of GL 2.1 §2.11.1.
    const VF nx = x / w, ny = y / w, nz = z / w;
    const VF vx = hn::Set(df, q.x), vy = hn::Set(df, q.y);
    const VF wx = (nx * half + half) * hn::Set(df, q.width) + vx;
    const VF wy = (ny * half + half) * hn::Set(df, q.height) + vy;
    const VF wz = hn::Set(df, q.depthNear) + hn::Set(df, q.depthSpan) * (nz * half + half);
    const VF limit = hn::Set(df, q.limit);
    const MF close =
        hn::And(hn::And(hn::Abs(wx - vx) <= limit, hn::Abs(wy - vy) <= limit), hn::IsFinite(wz));
    const MF usable = hn::And(inside, close);
    const VI unusable = hn::Set(di, q.unusable);
    code = hn::IfThenElse(hn::RebindMask(di, finite), code, unusable);
    code = hn::IfThenElse(hn::RebindMask(di, hn::AndNot(close, inside)), unusable, code);
    hn::StoreU(code, di, p.outcode + i);
    hn::StoreU(hn::IfThenElseZero(inside, wx), df, p.wx + i);
    hn::StoreU(hn::IfThenElseZero(inside, wy), df, p.wy + i);
    hn::StoreU(hn::IfThenElseZero(inside, wz), df, p.wz + i);
    hn::StoreU(hn::IfThenElseZero(usable, hn::Set(df, 1.0f) / w), df, p.invW + i);
    // × kSubpixelOne (256) is exact in float here (|window| < 2^23): rounding it to the nearest
    // integer, ties to even, is toFixed's llrint of the same product in double.
    const VF scale = hn::Set(df, float(kSubpixelOne));
    const VF sx = hn::IfThenElseZero(usable, wx * scale),
             sy = hn::IfThenElseZero(usable, wy * scale);
    hn::StoreU(hn::NearestInt(sx), di, p.fx + i);
    hn::StoreU(hn::NearestInt(sy), di, p.fy + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(ProjectKernel);

void projectPlanes(const ProjectParams& params, const ProjectPlanes& planes, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(ProjectKernel)(params, planes, count);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
