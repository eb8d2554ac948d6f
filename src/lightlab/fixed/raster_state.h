// The fixed-function raster state: face culling, winding, the depth test and depth range, and
// normal rescaling (glCullFace, glFrontFace, glDepthFunc, glDepthRange, GL_NORMALIZE). Plain
// data that scenes carry and raster/ consumes; the names are fixed/names.h's tables.
#pragma once

namespace lightlab {

enum class CullMode { None, Back, Front, FrontAndBack };
enum class FrontFace { CounterClockwise, Clockwise };
enum class DepthFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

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
