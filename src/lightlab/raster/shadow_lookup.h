// The SIMD kernel of the shadow-map lookup (shadow_lookup.cpp): many points of one receiver
// plane in one view of a light's map, PCF with taps one texel apart. In: the view's constants and
// the points (eye space, x, y, z planes); out: each point's visibility (1 off the map).
#pragma once

#include <cstddef>

namespace lightlab::raster::detail {

struct ShadowViewParams {
  float m[16];                ///< the view's clip space from eye space, column-major
  int size;                   ///< texels per side
  float zA, zB, near, texel;  ///< ShadowView's
  bool perspective;
  float light[3];  ///< the light's eye-space position (perspective: the bias along the ray)
  float bias, slopeBias;
  float gx, gy;  ///< the receiver plane's window depth per texel (unclamped) …
  bool edgeOn;   ///< … unless it is seen edge on
  /// The slope was found at the receiver's planePoint (the same for every batch of its points),
  /// not at a batch's first point in the view.
  bool slopeAtPlanePoint;
  int taps;  ///< per side
  const float* depth;
};

/// A light's views and how a point picks one, and which points the light reaches (the others get
/// 1 without a lookup: their light terms are zero whatever the visibility).
struct ShadowLightParams {
  int viewCount = 0;
  ShadowViewParams view[6];
  enum class Select { Single, Cascades, Cube } select = Select::Single;
  float cascadeEnd[4];       ///< Cascades: view k holds eye depths (−z) up to cascadeEnd[k]
  float worldFromEye[9];     ///< Cube: the rotation (column-major) the faces are chosen in
  float light[3];            ///< the light's eye-space position (Cube and the reach tests)
  bool reachSpot = false;    ///< outside the cone (dot(−L̂, spotDir)² < cos² …): not reached
  bool reachFacing = false;  ///< sign·n·L ≤ 0: not reached (the normals' planes are given)
  bool directional = false;  ///< L = towards, else light − p
  float towards[3], spotDir[3], cos2 = 0.0f, sign = 1.0f;
  float plane[3];                     ///< the receiver plane's unit normal (eye space)
  const float* planePoint = nullptr;  ///< a point of the plane (eye space), or null
  /// Sets a view's gx, gy and edgeOn (slopeKnown[k] once set) from planePoint, or where that is
  /// behind the view, from `point` (a fragment's).
  void (*slope)(ShadowViewParams& view, const float* point, const float* normal,
                const float* planePoint) = nullptr;
  bool slopeKnown[6] = {};
  /// The points' arrays (and the normals') hold whole vectors of 16 past any count: the last
  /// vector is read whole, its lanes past the count left out.
  bool padded = false;
  /// After a batch: forgets the slopes that were found at that batch's first point (the next batch
  /// finds its own, as every batch did alone).
  void endBatch() {
    for (int k = 0; k < viewCount; ++k) slopeKnown[k] = slopeKnown[k] && view[k].slopeAtPlanePoint;
  }
};

/// out[i]: the visibility of point i (x[i], y[i], z[i]) for i < count (nx, ny, nz: the shading
/// normals, read under reachFacing).
void shadowLookup(ShadowLightParams& params, std::size_t count, const float* x, const float* y,
                  const float* z, const float* nx, const float* ny, const float* nz, float* out);

}  // namespace lightlab::raster::detail
