// The fixed-function raster state: face culling, winding, the depth test and depth range, and
// normal rescaling (glCullFace, glFrontFace, glDepthFunc, glDepthRange, GL_NORMALIZE). Plain
// data that scenes carry and raster/ consumes; the names are fixed/names.h's tables.
#pragma once

namespace lightlab {

enum class CullMode { None, Back, Front, FrontAndBack };
enum class FrontFace { CounterClockwise, Clockwise };
enum class DepthFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

/// glDepthFunc's test: whether a fragment of depth z passes against the stored depth (the
/// scalar rule every renderer applies; the rasterizer's SIMD spans apply it lane-wise).
constexpr bool depthPasses(DepthFunc f, float z, float stored) {
  switch (f) {
    case DepthFunc::Never:
      return false;
    case DepthFunc::Less:
      return z < stored;
    case DepthFunc::Equal:
      return z == stored;
    case DepthFunc::LessEqual:
      return z <= stored;
    case DepthFunc::Greater:
      return z > stored;
    case DepthFunc::NotEqual:
      return z != stored;
    case DepthFunc::GreaterEqual:
      return z >= stored;
    case DepthFunc::Always:
      return true;
  }
  return true;  // not a DepthFunc: as Always
}

struct RasterState {
  CullMode cull = CullMode::None;
  FrontFace frontFace = FrontFace::CounterClockwise;
  bool depthTest = true;
  DepthFunc depthFunc = DepthFunc::Less;
  float clearDepth = 1.0f;  ///< glClearDepth, in [0, 1]
  /// glDepthRange(near, far): window z = near + (far − near)·(z_ndc + 1)/2, each clamped to [0, 1]
  float depthNear = 0.0f;
  float depthFar = 1.0f;
  bool normalize = true;       ///< GL_NORMALIZE
  bool rescaleNormal = false;  ///< GL_RESCALE_NORMAL
};

}  // namespace lightlab
