// Culling whole runs of an indexed mesh's triangles before the vertex stage, where the pipeline
// would cull every one of them anyway: a run all of whose triangles face away (under glCullFace)
// or lie outside one clip plane. The test is conservative with a proven margin — it skips a run
// only where the pipeline's own float facing test and outcodes cannot decide otherwise — so the
// picture is the same bits with and without it (docs/rasterizer.md, "Cluster culling").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace lightlab::raster {

/// [begin, end) of triangles or of vertices.
struct IndexRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool operator==(const IndexRange&) const = default;
};

/// What bounds a set of triangles in object space (computed in double from the float
/// positions, rounded outward).
struct ClusterBounds {
  glm::dvec3 center{0.0};  ///< of a sphere holding every corner
  double radius = 0.0;
  /// Every unit face normal (p1 − p0) × (p2 − p0) lies within the cone about `axis` (a unit
  /// vector) of half-angle β: cosCone = cos β, sinCone = sin β. No cone (cosCone ≤ 0, also for
  /// a set with a degenerate triangle): never culled by facing.
  glm::dvec3 axis{0.0};
  double cosCone = 0.0;
  double sinCone = 1.0;
  double minNormal = 0.0;  ///< the smallest |(p1 − p0) × (p2 − p0)| (twice the area)
  /// The largest distance from the centre to a triangle's plane, |n̂·(p0 − center)| (0 for a
  /// flat set; the sagitta for a patch of a curved surface).
  double thickness = 0.0;
  double maxEdge = 0.0;  ///< the longest edge
};

/// A run of consecutive triangles and the vertices they use: one or two index ranges (split
/// where the indices leave the widest gap, as between two rows of a grid).
struct TriangleCluster {
  ClusterBounds bounds;
  IndexRange triangles;
  IndexRange vertices[2];  ///< the second empty when one suffices
};

/// Clusters whose normals point the same way (a cell of an octahedral map of their cones' axes),
/// with their bounds together: one test may decide them all — those facing the eye, and those
/// well away from it.
struct ClusterGroup {
  ClusterBounds bounds;
  std::uint32_t firstMember = 0;  ///< into MeshClusters::members
  std::uint32_t endMember = 0;
};

struct MeshClusters {
  std::vector<TriangleCluster> clusters;
  std::vector<ClusterGroup> groups;
  std::vector<std::uint32_t> members;  ///< cluster indices, group by group (each cluster once)
};

/// The clusters of `indices` (whole triangles, each below positions.size()), in order, of
/// `perCluster` triangles each (the last one fewer), in groups of at most `perGroup` clusters.
MeshClusters buildClusters(std::span<const glm::vec3> positions,
                           std::span<const std::uint32_t> indices, std::uint32_t perCluster = 32,
                           std::uint32_t perGroup = 8);

/// What the pipeline does with a mesh's triangles this frame.
struct ClusterCullParams {
  glm::mat4 viewFromObject{1.0f};  ///< the float matrices the vertex stage multiplies by, in turn
  glm::mat4 clipFromView{1.0f};
  float viewportX = 0.0f, viewportY = 0.0f, viewportWidth = 1.0f, viewportHeight = 1.0f;
  float guardBand = 1.0f;  ///< the pipeline's clipping guard band (|x|, |y| ≤ guardBand·w)
  /// Facing culling as PipelineState::cull with frontFace: cullBack / cullFront (both, or
  /// neither: no facing test here) and whether counter-clockwise is front.
  bool cullBack = false;
  bool cullFront = false;
  bool ccwFront = true;
};

/// Counts of what cullClusters decided.
struct ClusterCullStats {
  std::size_t backFacing = 0;  ///< triangles in runs that face away
  std::size_t outside = 0;     ///< triangles in runs outside a clip plane
  std::size_t tests = 0;       ///< clusters and groups tested
};

/// The triangles of the clusters that may be drawn (merged, in order) and the vertex ranges they
/// read (merged, ascending); both cleared first. Every triangle left out is one the pipeline
/// would drop: all of it outside one clip plane, or culled by its float facing test. `scratch`
/// holds a verdict per cluster (the caller keeps it, so that steady frames allocate nothing).
ClusterCullStats cullClusters(const MeshClusters& clusters, const ClusterCullParams& params,
                              std::vector<IndexRange>& triangles, std::vector<IndexRange>& vertices,
                              std::vector<std::uint8_t>& scratch);

}  // namespace lightlab::raster
