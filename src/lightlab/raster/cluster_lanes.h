// Cluster culling's test (clusters.h), for many bounds at once: one SIMD lane per cluster or
// group, each lane computing in double exactly what the one-at-a-time reference
// (clusterVerdict) computes — the same IEEE operations in the same order, no fused multiply-add,
// std::max's choice where an operand is NaN — so that both give the same verdict everywhere
// (tests hold them to it).
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/raster/clusters.h"

namespace lightlab::raster::detail {

/// float's unit roundoff: |fl(x) − x| ≤ u·|x|.
inline constexpr double kU = 0x1p-24;

/// What the test reads of a mesh's frame, computed once per mesh and frame (clusterFrameOf).
struct ClusterFrame {
  glm::dvec4 rx, ry, rz, rw;  ///< rows x, y, z, w of projection · modelview
  double lx, ly, lw;          ///< lengths of the x, y, w rows' x, y, z parts
  double planeLength[6];      ///< and of the outcode planes' (w ± z, G·w ± x, G·w ± y)
  glm::dmat4 absolute;        ///< |projection| · |modelview|: what rounding scales with
  glm::dvec3 uBar;            ///< the centre of projection (ū, u₃)
  double u3;
  double tau;   ///< the sign of the area the pipeline culls
  bool facing;  ///< facing culling on
  double W, H, G, vx, vy;
};

ClusterFrame clusterFrameOf(const ClusterCullParams& params);

enum class Verdict : std::uint8_t {
  kOutside,  ///< every corner outside one clip plane
  kCulled,   ///< inside, and every triangle culled by its facing
  kKeepAll,  ///< inside, and no subset can be culled by its facing
  kInside,   ///< inside, undecided
  kStraddle  ///< neither inside nor outside
};

/// The reference: the verdict on bounds `c`. `knownInside`: a group holding these bounds was
/// inside (no plane test needed).
Verdict clusterVerdict(const ClusterFrame& f, const ClusterBounds& c, bool knownInside);

/// Where the bounds are: item j's ClusterBounds at base + stride·index_j doubles (records of
/// `stride` doubles, TriangleCluster's or ClusterGroup's), index_j = indices[j] or, without
/// indices, j.
struct BoundsTable {
  const double* base = nullptr;
  std::size_t stride = 0;
};

/// out[j] = clusterVerdict(f, item j's bounds, knownInside[j] (false without knownInside)) for
/// j in [0, n).
void clusterVerdicts(const ClusterFrame& f, BoundsTable table, const std::uint32_t* indices,
                     const bool* knownInside, std::size_t n, Verdict* out);

}  // namespace lightlab::raster::detail
