#include "lightlab/raster/clusters.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "lightlab/raster/cluster_lanes.h"

namespace lightlab::raster {
namespace {

using detail::ClusterFrame;
using detail::kU;
using detail::Verdict;

glm::dvec4 row(const glm::dmat4& m, int k) {
  return {m[0][k], m[1][k], m[2][k], m[3][k]};
}
glm::dvec3 xyz(const glm::dvec4& v) {
  return {v.x, v.y, v.z};
}
double at(const glm::dvec4& r, const glm::dvec3& p) {
  return r.x * p.x + r.y * p.y + r.z * p.z + r.w;
}
glm::dmat4 absolute(const glm::dmat4& m) {
  glm::dmat4 a;
  for (int c = 0; c < 4; ++c) a[c] = glm::abs(m[c]);
  return a;
}
double det3(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::dot(a, glm::cross(b, c));
}

}  // namespace

namespace {

// The bounds of the triangles in `runs` of `indices`.
ClusterBounds boundsOf(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                       std::span<const IndexRange> runs) {
  const double up = 1.0 + 1e-9, down = 1.0 - 1e-9;  // outward rounding of what double computes
  ClusterBounds c;
  auto corner = [&](std::size_t t, int k) {
    return glm::dvec3(positions[indices[3 * t + std::size_t(k)]]);
  };
  // Every triangle of the runs, in order.
  auto each = [&](auto&& f) {
    for (const IndexRange& r : runs) {
      for (std::size_t t = r.begin; t < r.end; ++t) f(t);
    }
  };
  glm::dvec3 boxMin(INFINITY), boxMax(-INFINITY), normalSum(0.0);
  c.minNormal = INFINITY;
  bool degenerate = false;
  each([&](std::size_t t) {
    const glm::dvec3 p[3] = {corner(t, 0), corner(t, 1), corner(t, 2)};
    for (int k = 0; k < 3; ++k) {
      boxMin = glm::min(boxMin, p[k]), boxMax = glm::max(boxMax, p[k]);
      c.maxEdge = std::max(c.maxEdge, glm::length(p[(k + 1) % 3] - p[k]));
    }
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double length = glm::length(n);
    if (!(length > 0.0) || !std::isfinite(length)) {
      degenerate = true;
      return;
    }
    c.minNormal = std::min(c.minNormal, length);
    normalSum += n / length;
  });
  c.center = (boxMin + boxMax) * 0.5;
  each([&](std::size_t t) {
    for (int k = 0; k < 3; ++k) c.radius = std::max(c.radius, glm::length(corner(t, k) - c.center));
  });
  c.radius = c.radius * up + 1e-30;
  c.maxEdge *= up;
  c.minNormal *= down;
  // The cone of the unit normals about their mean direction.
  const double sumLength = glm::length(normalSum);
  if (!degenerate && sumLength > 0.0 && std::isfinite(sumLength)) {
    c.axis = normalSum / sumLength;
    double cosCone = 1.0;
    each([&](std::size_t t) {
      const glm::dvec3 p0 = corner(t, 0);
      const glm::dvec3 n = glm::normalize(glm::cross(corner(t, 1) - p0, corner(t, 2) - p0));
      cosCone = std::min(cosCone, glm::dot(n, c.axis));
      c.thickness = std::max(c.thickness, std::abs(glm::dot(n, p0 - c.center)));
    });
    c.thickness = c.thickness * up + 1e-12 * c.radius;
    c.cosCone = cosCone - 1e-9;
    c.sinCone = std::min(1.0, std::sqrt(std::max(0.0, 1.0 - c.cosCone * c.cosCone)) + 1e-9);
  }
  if (degenerate || !(c.cosCone > 0.0) || !std::isfinite(c.radius)) {
    c.axis = glm::dvec3(0.0);
    c.cosCone = 0.0;
    c.sinCone = 1.0;
    c.minNormal = 0.0;
  }
  return c;
}

}  // namespace

// The cheap decisions come first: half of a closed mesh faces the eye and is rejected after a
// few products. (The lanes' version, cluster_lanes.cpp, follows it operation for operation.)
Verdict detail::clusterVerdict(const ClusterFrame& f, const ClusterBounds& c, bool knownInside) {
  const glm::dvec3& o = c.center;
  const double r = c.radius;
  const double x = at(f.rx, o), y = at(f.ry, o), w = at(f.rw, o);
  const double dx = r * f.lx, dy = r * f.ly, dw = r * f.lw;
  // What float rounding in the vertex stage (eye = modelview·p, clip = projection·eye: a few
  // roundings of sums of |terms|) can move clip coordinates by.
  auto errorOf = [&] {
    const glm::dvec4 bound = f.absolute * glm::dvec4(glm::abs(o) + r, 1.0);
    return std::pair{bound, 32.0 * kU * bound};
  };
  if (!knownInside) {
    const auto [bound, err] = errorOf();
    const double z = at(f.rz, o);
    // The outcode planes d ≥ 0 (near, far, right, left, top, bottom): centre, spread, error.
    const double zw = err.z + err.w + 4.0 * kU * (bound.z + bound.w);
    const double gx = f.G * err.w + err.x + 4.0 * kU * (f.G * bound.w + bound.x);
    const double gy = f.G * err.w + err.y + 4.0 * kU * (f.G * bound.w + bound.y);
    const double* l = f.planeLength;
    const double planes[6][3] = {{z + w, r * l[0], zw},       {w - z, r * l[1], zw},
                                 {f.G * w - x, r * l[2], gx}, {f.G * w + x, r * l[3], gx},
                                 {f.G * w - y, r * l[4], gy}, {f.G * w + y, r * l[5], gy}};
    bool inside = true;
    for (const auto& p : planes) {
      if (p[0] + p[1] + p[2] < 0.0) return Verdict::kOutside;
      if (!(p[0] - p[1] - p[2] > 0.0)) inside = false;
    }
    if (!inside) return Verdict::kStraddle;
  }
  if (!f.facing || !(c.cosCone > 0.0)) return f.facing ? Verdict::kInside : Verdict::kKeepAll;
  // n̂·(ū − u₃·p0) on the culled side (τ), over the cone of normals and the sphere of corners:
  // from `along` the axis and `across` it.
  const glm::dvec3 v = -f.tau * (f.uBar - f.u3 * o);
  const double along = glm::dot(c.axis, v);
  // (ū − u₃·p0 differs from the centre's by u₃·(p0 − centre), of which n̂ sees only the part
  // along itself: at most the thickness.)
  const double wobble = std::abs(f.u3) * c.thickness;
  if (!(along > 0.0)) {
    // No normal of the cone reaches the culled side: nothing inside can be culled.
    const double vv = glm::dot(v, v);
    const double across = std::sqrt(std::max(0.0, vv - along * along) + 1e-12 * vv);
    return along * c.cosCone + across * c.sinCone + wobble < 0.0 ? Verdict::kKeepAll
                                                                 : Verdict::kInside;
  }
  const double across = glm::length(glm::cross(c.axis, v));
  const double g = along * c.cosCone - across * c.sinCone - wobble;
  if (!(g > 0.0) || !(c.minNormal > 0.0)) return Verdict::kInside;
  const auto [bound, err] = errorOf();
  const double wMin = w - dw - err.w, wMax = w + dw + err.w;
  if (!(wMin > 0.0)) return Verdict::kInside;
  // τ·area ≥ (W·H/4)·|N|·g/w_max³ (the area of cullClusters's identity).
  const double lower = f.W * f.H * 0.25 * c.minNormal * g;
  // What the pipeline's float area (faceAndCull: the sum of x_i·y_j − x_j·y_i over window
  // coordinates) can be off by: 6u·Mx·My + 16u·M·E for |x| ≤ Mx, |y| ≤ My and edges up to E,
  // plus 6·E·δ for window coordinates off by δ from the exact projection. (Each product is of
  // an x and a y; second-order terms are far below the 1 % added.)
  const double invW = 1.0 / wMin;
  const double ndcX = (std::abs(x) + dx) * invW, ndcY = (std::abs(y) + dy) * invW;
  const double mx = f.vx + f.W * (ndcX + 1.0) * 0.5, my = f.vy + f.H * (ndcY + 1.0) * 0.5;
  const double big = std::max(mx, my);
  const double edge =
      (f.W * 0.5 * (f.lx + ndcX * f.lw) + f.H * 0.5 * (f.ly + ndcY * f.lw)) * c.maxEdge * invW;
  const double ndcMax = std::max(ndcX, ndcY);
  const double ndcError = (std::max(err.x, err.y) + ndcMax * err.w) * invW + 4.0 * kU * ndcMax;
  const double delta = (f.W + f.H) * 0.5 * ndcError + 8.0 * kU * (f.W + f.H + f.vx + f.vy + big);
  const double margin = 1.01 * kU * (6.0 * mx * my + 18.0 * big * edge) + 12.0 * edge * delta;
  if (lower > margin * wMax * wMax * wMax && std::isfinite(lower)) return Verdict::kCulled;
  return Verdict::kInside;
}

namespace {

// Splits a cluster's vertex indices where they leave the widest gap.
void vertexRangesOf(std::span<const std::uint32_t> indices, std::size_t first, std::size_t last,
                    std::vector<std::uint32_t>& scratch, IndexRange (&out)[2]) {
  scratch.assign(indices.begin() + std::ptrdiff_t(3 * first),
                 indices.begin() + std::ptrdiff_t(3 * last));
  std::sort(scratch.begin(), scratch.end());
  std::size_t split = 0;
  std::uint32_t widest = 0;
  for (std::size_t i = 1; i < scratch.size(); ++i) {
    if (scratch[i] - scratch[i - 1] > widest) widest = scratch[i] - scratch[i - 1], split = i;
  }
  if (widest > 1) {
    out[0] = {scratch.front(), scratch[split - 1] + 1};
    out[1] = {scratch[split], scratch.back() + 1};
  } else {
    out[0] = {scratch.front(), scratch.back() + 1};
    out[1] = {};
  }
}

}  // namespace

MeshClusters buildClusters(std::span<const glm::vec3> positions,
                           std::span<const std::uint32_t> indices, std::uint32_t perCluster,
                           std::uint32_t perGroup) {
  MeshClusters m;
  const std::size_t count = indices.size() / 3;
  perCluster = std::max<std::uint32_t>(perCluster, 1);
  perGroup = std::max<std::uint32_t>(perGroup, 1);
  m.clusters.reserve((count + perCluster - 1) / perCluster);
  std::vector<std::uint32_t> scratch;
  for (std::size_t first = 0; first < count; first += perCluster) {
    const std::size_t last = std::min(count, first + perCluster);
    TriangleCluster c;
    c.triangles = {std::uint32_t(first), std::uint32_t(last)};
    c.bounds = boundsOf(positions, indices, {&c.triangles, 1});
    vertexRangesOf(indices, first, last, scratch, c.vertices);
    m.clusters.push_back(c);
  }
  // Groups: the clusters by the direction of their cone's axis, in cells of an octahedral map
  // (8 × 8 over the sphere of directions; clusters without a cone in a cell of their own), each
  // cell's in order, perGroup at a time.
  constexpr int kCells = 8;
  std::vector<std::vector<std::uint32_t>> cells(kCells * kCells + 1);
  for (std::uint32_t i = 0; i < m.clusters.size(); ++i) {
    const ClusterBounds& b = m.clusters[i].bounds;
    std::size_t cell = kCells * kCells;
    if (b.cosCone > 0.0) {
      const glm::dvec3& a = b.axis;
      const double l1 = std::abs(a.x) + std::abs(a.y) + std::abs(a.z);
      double u = a.x / l1, v = a.y / l1;
      if (a.z < 0.0) {  // the lower half folded over the diagonals
        const double fu = (1.0 - std::abs(v)) * (u < 0.0 ? -1.0 : 1.0);
        const double fv = (1.0 - std::abs(u)) * (v < 0.0 ? -1.0 : 1.0);
        u = fu, v = fv;
      }
      const int cu = std::clamp(int((u + 1.0) * 0.5 * kCells), 0, kCells - 1);
      const int cv = std::clamp(int((v + 1.0) * 0.5 * kCells), 0, kCells - 1);
      cell = std::size_t(cv * kCells + cu);
    }
    cells[cell].push_back(i);
  }
  std::vector<IndexRange> runs;
  for (const std::vector<std::uint32_t>& cell : cells) {
    for (std::size_t first = 0; first < cell.size(); first += perGroup) {
      const std::size_t last = std::min(cell.size(), first + perGroup);
      ClusterGroup g;
      g.firstMember = std::uint32_t(m.members.size());
      runs.clear();
      for (std::size_t k = first; k < last; ++k) {
        m.members.push_back(cell[k]);
        runs.push_back(m.clusters[cell[k]].triangles);
      }
      g.endMember = std::uint32_t(m.members.size());
      g.bounds = boundsOf(positions, indices, runs);
      m.groups.push_back(g);
    }
  }
  return m;
}

// The frame's rows, lengths and centre of projection that the test reads, for the object's
// modelview and projection in q.
ClusterFrame detail::clusterFrameOf(const ClusterCullParams& q) {
  ClusterFrame f;
  const glm::dmat4 modelview(q.viewFromObject), projection(q.clipFromView);
  const glm::dmat4 mvp = projection * modelview;
  f.absolute = absolute(projection) * absolute(modelview);
  f.rx = row(mvp, 0), f.ry = row(mvp, 1), f.rz = row(mvp, 2), f.rw = row(mvp, 3);
  const glm::dvec3 ax = xyz(f.rx), ay = xyz(f.ry), aw = xyz(f.rw);
  f.lx = glm::length(ax), f.ly = glm::length(ay);
  f.lw = glm::length(aw);
  const glm::dvec3 az = xyz(f.rz);
  const double G = q.guardBand;
  const glm::dvec3 planeRows[6] = {aw + az,     aw - az,     G * aw - ax,
                                   G * aw + ax, G * aw - ay, G * aw + ay};
  for (int k = 0; k < 6; ++k) f.planeLength[k] = glm::length(planeRows[k]);
  // The centre of projection u (A·u = 0 for A the x, y and w rows): the window-space signed
  // area of object-space triangle p0 p1 p2 is then exactly
  //   −(W·H/4) · ((p1 − p0) × (p2 − p0)) · (ū − u₃·p0) / (w0·w1·w2),
  // from Cauchy–Binet on the 3×3 determinant of the corners' clip x, y and w.
  const glm::dvec3 tr(f.rx.w, f.ry.w, f.rw.w);
  const glm::dvec3 c0(ax.x, ay.x, aw.x), c1(ax.y, ay.y, aw.y), c2(ax.z, ay.z, aw.z);
  f.uBar = {-det3(c1, c2, tr), det3(c0, c2, tr), -det3(c0, c1, tr)};
  f.u3 = det3(c0, c1, c2);
  f.facing = q.cullBack != q.cullFront;
  // With counter-clockwise front and back faces culled, the pipeline culls area ≤ 0.
  f.tau = (q.ccwFront == q.cullBack) ? -1.0 : 1.0;
  f.W = q.viewportWidth, f.H = q.viewportHeight, f.G = q.guardBand;
  f.vx = std::abs(double(q.viewportX)), f.vy = std::abs(double(q.viewportY));
  return f;
}

namespace {

// Adds the non-empty range v to vertices, a sorted list of disjoint, non-touching ranges,
// merging it with those it touches. The clusters' ranges come nearly in order (a few steps back
// at most), so the usual cases come first.
void addVertexRange(std::vector<IndexRange>& vertices, const IndexRange& v) {
  // v after the last range, or starting within the last, or within the one before it and
  // ending before the last (a grid's clusters read two rows of vertices, so their ranges
  // alternate between the last two).
  const std::size_t size = vertices.size();
  if (size == 0 || v.begin > vertices[size - 1].end) {
    vertices.push_back(v);
    return;
  }
  if (IndexRange& last = vertices[size - 1]; v.begin >= last.begin) {
    last.end = std::max(last.end, v.end);
    return;
  }
  if (size >= 2) {
    IndexRange& before = vertices[size - 2];
    if (v.begin >= before.begin && v.begin <= before.end && v.end < vertices[size - 1].begin) {
      before.end = std::max(before.end, v.end);
      return;
    }
  }
  std::size_t hi = size;
  while (hi > 0 && vertices[hi - 1].begin > v.end) --hi;  // [hi, size): after v
  std::size_t lo = hi;
  while (lo > 0 && vertices[lo - 1].end >= v.begin) --lo;  // [lo, hi): touching v
  if (lo == hi) {
    vertices.insert(vertices.begin() + std::ptrdiff_t(hi), v);
  } else {
    vertices[lo] = {std::min(vertices[lo].begin, v.begin), std::max(vertices[hi - 1].end, v.end)};
    vertices.erase(vertices.begin() + std::ptrdiff_t(lo + 1),
                   vertices.begin() + std::ptrdiff_t(hi));
  }
}

// Appends cluster c's triangles to triangles (joining a range that ends where c's begins) and
// its vertex ranges to vertices (sorted and merged).
void keepCluster(const TriangleCluster& c, std::vector<IndexRange>& triangles,
                 std::vector<IndexRange>& vertices) {
  if (!triangles.empty() && triangles.back().end == c.triangles.begin) {
    triangles.back().end = c.triangles.end;
  } else {
    triangles.push_back(c.triangles);
  }
  for (const IndexRange& v : c.vertices) {
    if (v.begin < v.end) addVertexRange(vertices, v);
  }
}

// Each cluster's verdict into verdicts (one per cluster of m), by its group's test where that
// decides (groupVerdicts: one per group); stats counts the tests. The groups are tested all at
// once, then the members their verdicts leave undecided, many at a time.
void clusterVerdicts(const MeshClusters& m, const ClusterFrame& f, Verdict* verdicts,
                     Verdict* groupVerdicts, ClusterCullStats& stats) {
  static_assert(sizeof(ClusterGroup) % sizeof(double) == 0 &&
                sizeof(TriangleCluster) % sizeof(double) == 0);
  if (m.groups.empty() || m.clusters.empty()) return;
  detail::clusterVerdicts(
      f,
      {reinterpret_cast<const double*>(&m.groups[0].bounds), sizeof(ClusterGroup) / sizeof(double)},
      nullptr, nullptr, m.groups.size(), groupVerdicts);
  stats.tests += m.groups.size();
  const detail::BoundsTable clusters{reinterpret_cast<const double*>(&m.clusters[0].bounds),
                                     sizeof(TriangleCluster) / sizeof(double)};
  constexpr std::size_t kPending = 256;
  std::uint32_t pending[kPending];
  bool knownInside[kPending];
  Verdict found[kPending];
  std::size_t count = 0;
  auto testPending = [&] {
    detail::clusterVerdicts(f, clusters, pending, knownInside, count, found);
    for (std::size_t j = 0; j < count; ++j) verdicts[pending[j]] = found[j];
    stats.tests += count;
    count = 0;
  };
  for (std::size_t g = 0; g < m.groups.size(); ++g) {
    const Verdict group = groupVerdicts[g];
    const bool undecided = group == Verdict::kInside || group == Verdict::kStraddle;
    for (std::uint32_t k = m.groups[g].firstMember; k < m.groups[g].endMember; ++k) {
      const std::uint32_t i = m.members[k];
      if (!undecided) {
        verdicts[i] = group;
        continue;
      }
      pending[count] = i;
      knownInside[count] = group == Verdict::kInside;
      if (++count == kPending) testPending();
    }
  }
  if (count != 0) testPending();
}

}  // namespace

ClusterCullStats cullClusters(const MeshClusters& m, const ClusterCullParams& q,
                              std::vector<IndexRange>& triangles, std::vector<IndexRange>& vertices,
                              std::vector<std::uint8_t>& scratch) {
  triangles.clear();
  vertices.clear();
  ClusterCullStats stats;
  const ClusterFrame f = detail::clusterFrameOf(q);
  // Each cluster's verdict (and each group's, after them), then the clusters kept in order.
  scratch.resize(m.clusters.size() + m.groups.size());
  auto* verdicts = reinterpret_cast<Verdict*>(scratch.data());
  static_assert(sizeof(Verdict) == 1);
  clusterVerdicts(m, f, verdicts, verdicts + m.clusters.size(), stats);
  for (std::size_t i = 0; i < m.clusters.size(); ++i) {
    const TriangleCluster& c = m.clusters[i];
    const std::size_t n = c.triangles.end - c.triangles.begin;
    if (verdicts[i] == Verdict::kOutside) {
      stats.outside += n;
    } else if (verdicts[i] == Verdict::kCulled) {
      stats.backFacing += n;
    } else {
      keepCluster(c, triangles, vertices);
    }
  }
  return stats;
}

}  // namespace lightlab::raster
