#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/geometry/shapes.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/simd.h"
#include "lightlab/raster/cluster_lanes.h"
#include "lightlab/raster/clusters.h"
#include "lightlab/raster/project.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/span.h"
#include "lightlab/raster/stage.h"
#include "lightlab/raster/texture.h"
#include "lightlab/raster/transform.h"

namespace lightlab::raster {
namespace {

// cullClusters' vertex ranges: for kept clusters, the union of theirs, sorted and merged (touching
// ones too), whatever order they come in — in particular as a grid's clusters give them,
// alternating between two rows of vertices, which a fast path merges without searching.
TEST(Clusters, VertexRangesAreTheMergedUnionOfTheKeptClusters) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    MeshClusters m;
    // Small bounds at the centre of the clip volume (the matrices are the identity) and no
    // normal cone: every cluster is kept.
    ClusterBounds inside;
    inside.center = glm::dvec3(0.0, 0.0, 0.0);
    inside.radius = 0.01;
    const int n = 1 + int(rng() % 40);
    const bool grid = trial % 2 == 0;
    const unsigned span = 1 + unsigned(rng() % 300);
    for (int c = 0; c < n; ++c) {
      TriangleCluster t;
      t.bounds = inside;
      t.triangles = {std::uint32_t(c), std::uint32_t(c + 1)};
      for (IndexRange& r : t.vertices) {
        const unsigned length = unsigned(rng() % 20);
        // A grid: row k's next piece, then row k + 1's (the rows `span` apart); else anywhere.
        const unsigned begin =
            grid ? unsigned(&r - t.vertices) * span + unsigned(c) * 6 + unsigned(rng() % 3)
                 : unsigned(rng() % span);
        r = {begin, begin + length};
      }
      m.clusters.push_back(t);
      m.members.push_back(std::uint32_t(c));
    }
    m.groups.push_back({inside, 0, std::uint32_t(n)});
    std::vector<IndexRange> triangles, vertices;
    std::vector<std::uint8_t> scratch;
    const ClusterCullStats stats =
        cullClusters(m, ClusterCullParams{}, triangles, vertices, scratch);
    ASSERT_EQ(stats.backFacing + stats.outside, 0u) << trial;
    // Expected: the maximal runs of the indices that some range covers.
    std::vector<bool> covered;
    for (const TriangleCluster& t : m.clusters) {
      for (const IndexRange& r : t.vertices) {
        if (covered.size() < r.end) covered.resize(r.end, false);
        for (std::uint32_t v = r.begin; v < r.end; ++v) covered[v] = true;
      }
    }
    std::vector<IndexRange> expected;
    for (std::uint32_t v = 0; v < covered.size(); ++v) {
      if (!covered[v]) continue;
      if (!expected.empty() && expected.back().end == v) {
        ++expected.back().end;
      } else {
        expected.push_back({v, v + 1});
      }
    }
    EXPECT_EQ(vertices, expected) << "trial " << trial << (grid ? " (grid)" : "");
    ASSERT_EQ(triangles.size(), 1u);
    EXPECT_EQ(triangles[0], (IndexRange{0, std::uint32_t(n)}));
  }
}

// The lanes' cluster test against the one-at-a-time reference, verdict for verdict, on every
// SIMD target: the clusters and groups of a UV sphere and a flat grid under random views
// (perspective and orthographic, viewports off the origin, every culling mode and winding), and
// random bounds with odd values (zero and NaN fields, no cone, huge radii), with and without a
// group's "inside"; counts that leave partial vectors. Each verdict has to turn up, so that the
// comparison covers every branch.
TEST(Clusters, LanesGiveTheReferenceVerdicts) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0), p(0.0, 1.0);
  const Mesh sphere = uvSphere(1.0f, 48, 24);
  const Mesh grid = planeGrid(4.0f, 4.0f, 24, 24);
  const MeshClusters meshes[2] = {buildClusters(sphere.positions, sphere.indices, 16),
                                  buildClusters(grid.positions, grid.indices, 16)};
  std::vector<ClusterBounds> bounds;
  for (const MeshClusters& m : meshes) {
    for (const TriangleCluster& c : m.clusters) bounds.push_back(c.bounds);
    for (const ClusterGroup& g : m.groups) bounds.push_back(g.bounds);
  }
  const std::size_t fromMeshes = bounds.size();
  for (int k = 0; k < 600; ++k) {
    ClusterBounds b;
    b.center = {3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng)};
    b.radius = k % 50 == 0 ? 1e300 : std::pow(10.0, 2.0 * u(rng) - 1.0);
    const glm::dvec3 a(u(rng), u(rng), u(rng));
    b.axis = k % 17 == 0 ? glm::dvec3(0.0) : glm::normalize(a);
    b.cosCone = k % 13 == 0 ? 0.0 : 1.2 * p(rng) - 0.1;
    b.sinCone = std::sqrt(std::max(0.0, 1.0 - b.cosCone * b.cosCone));
    b.minNormal = k % 11 == 0 ? 0.0 : 0.1 * p(rng);
    b.thickness = 0.1 * p(rng);
    b.maxEdge = 0.5 * p(rng);
    if (k % 37 == 0) b.center.y = std::numeric_limits<double>::quiet_NaN();
    if (k % 41 == 0) b.thickness = std::numeric_limits<double>::infinity();
    bounds.push_back(b);
  }
  // The bounds as groups' records are laid out, one after another.
  std::vector<ClusterGroup> table(bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i) table[i].bounds = bounds[i];
  std::size_t seen[5] = {};
  std::size_t mismatches = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ClusterCullParams q;
    const glm::dvec3 eye(8.0 * u(rng), 8.0 * u(rng), 3.0 + 8.0 * p(rng));
    q.viewFromObject = glm::lookAt(glm::vec3(eye), glm::vec3(float(u(rng)), float(u(rng)), 0.0f),
                                   glm::vec3(0.0f, 1.0f, 0.0f));
    q.clipFromView = trial % 5 == 4 ? glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, 0.5f, 40.0f)
                                    : glm::perspective(float(0.3 + p(rng)), 1.5f, 0.5f, 40.0f);
    q.viewportX = trial % 3 == 0 ? float(200.0 * p(rng)) : 0.0f;
    q.viewportY = trial % 3 == 0 ? float(-100.0 * p(rng)) : 0.0f;
    q.viewportWidth = float(64 + rng() % 1920);
    q.viewportHeight = float(64 + rng() % 1080);
    q.guardBand = trial % 4 == 0 ? 1.0f : 8.0f;
    q.cullBack = trial % 4 != 1;
    q.cullFront = trial % 4 == 2;
    q.ccwFront = trial % 2 == 0;
    const detail::ClusterFrame f = detail::clusterFrameOf(q);
    for (const bool knownInside : {false, true}) {
      std::vector<detail::Verdict> expected(bounds.size());
      for (std::size_t i = 0; i < bounds.size(); ++i) {
        expected[i] = detail::clusterVerdict(f, bounds[i], knownInside);
        ++seen[int(expected[i])];
      }
      // Every item, then every third (by index) and a count a vector does not divide.
      std::vector<std::uint32_t> every3;
      for (std::uint32_t i = 0; i < bounds.size(); i += 3) every3.push_back(i);
      const std::unique_ptr<bool[]> known(new bool[bounds.size()]);
      for (std::size_t i = 0; i < bounds.size(); ++i) known[i] = knownInside;
      for (const std::int64_t t : simd::targets()) {
        const simd::ForceTarget force(t);
        const detail::BoundsTable at{reinterpret_cast<const double*>(&table[0].bounds),
                                     sizeof(ClusterGroup) / sizeof(double)};
        std::vector<detail::Verdict> all(bounds.size()), some(every3.size());
        detail::clusterVerdicts(f, at, nullptr, knownInside ? known.get() : nullptr, bounds.size(),
                                all.data());
        detail::clusterVerdicts(f, at, every3.data(), known.get(), every3.size() - 1, some.data());
        for (std::size_t i = 0; i < bounds.size(); ++i) {
          if (all[i] != expected[i] && ++mismatches <= 10) {
            ADD_FAILURE() << simd::targetName(t) << " trial " << trial << " bounds " << i
                          << (i < fromMeshes ? " (a mesh's)" : "") << ": " << int(all[i]) << " for "
                          << int(expected[i]) << (knownInside ? " (known inside)" : "");
          }
        }
        for (std::size_t j = 0; j + 1 < every3.size(); ++j) {
          if (some[j] != expected[every3[j]]) ++mismatches;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
  for (int v = 0; v < 5; ++v) EXPECT_GT(seen[v], 50u) << "verdict " << v << " never came up";
}

// The SIMD vertex transform against glm's matrix products and transformNormal, bit for bit, on
// every SIMD target: random matrices (perspective, rotation, non-uniform scale), positions and
// normals (some zero), GL_NORMALIZE and GL_RESCALE_NORMAL on and off, a count that leaves a
// partial batch.
TEST(Raster, SimdTransformGivesTheBitsOfGlm) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f), a(0.1f, 3.0f);
  constexpr std::size_t kCount = 1003;
  std::vector<glm::vec3> positions(kCount), normals(kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    positions[i] = {u(rng), u(rng), u(rng)};
    normals[i] = i % 97 == 0 ? glm::vec3(0.0f) : glm::vec3(u(rng), u(rng), u(rng));
  }
  for (int trial = 0; trial < 8; ++trial) {
    const glm::mat4 modelview =
        glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), {u(rng), u(rng), u(rng) - 30.0f}),
                               a(rng), glm::vec3(u(rng), u(rng), u(rng))),
                   {a(rng), a(rng), a(rng)});
    const glm::mat4 projection = glm::perspective(a(rng) * 0.5f, a(rng), 0.1f, 100.0f);
    const NormalTransform nt = makeNormalTransform(modelview, trial % 2 == 1, trial % 4 >= 2);
    detail::TransformParams params{};
    std::copy_n(&modelview[0][0], 16, params.modelview);
    std::copy_n(&projection[0][0], 16, params.projection);
    std::copy_n(&nt.matrix[0][0], 9, params.normal);
    params.rescale = nt.rescale;
    params.normalize = nt.normalize;
    for (const std::int64_t t : simd::targets()) {
      const simd::ForceTarget force(t);
      std::vector<float> plane(10 * kCount, -1.0f);
      auto at = [&](int k) { return plane.data() + std::size_t(k) * kCount; };
      const detail::TransformPlanes planes{at(0), at(1), at(2), at(3), at(4),
                                           at(5), at(6), at(7), at(8), at(9)};
      detail::transformVertices(params, &positions[0].x, &normals[0].x, kCount, planes);
      std::size_t mismatches = 0;
      for (std::size_t i = 0; i < kCount; ++i) {
        const glm::vec3 eye = glm::vec3(modelview * glm::vec4(positions[i], 1.0f));
        const glm::vec3 n = transformNormal(nt, normals[i]);
        const glm::vec4 clip = projection * glm::vec4(eye, 1.0f);
        const float expected[10] = {eye.x, eye.y,  eye.z,  n.x,    n.y,
                                    n.z,   clip.x, clip.y, clip.z, clip.w};
        for (int k = 0; k < 10; ++k) {
          mismatches +=
              std::bit_cast<std::uint32_t>(at(k)[i]) != std::bit_cast<std::uint32_t>(expected[k]);
        }
      }
      EXPECT_EQ(mismatches, 0u) << simd::targetName(t) << " trial " << trial;
    }
  }
}

// The projection's records (projectRecords) hold exactly what its planes (projectPlanes) give,
// for positions inside, outside each clip plane, non-finite and far, over a count that leaves a
// partial vector, on every SIMD target; nothing past the count is written.
TEST(Raster, ProjectionRecordsHoldThePlanes) {
  constexpr std::size_t kCount = 45, kPadded = 48;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f), w(0.1f, 4.0f);
  std::vector<float> in[4];
  for (auto& plane : in) plane.assign(kPadded, 0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < kPadded; ++i) {
    const float ww = i < kCount ? w(rng) : 1.0f;
    in[3][i] = ww;
    for (int k = 0; k < 3; ++k) in[k][i] = i < kCount ? u(rng) * ww : 0.0f;
  }
  in[0][3] = nan, in[3][7] = std::numeric_limits<float>::infinity(), in[1][11] = 1e30f;
  in[2][13] = -5.0f * in[3][13], in[0][17] = 2e6f;
  const detail::ProjectParams params{
      4.0f, 640.0f, 480.0f, 3.0f, -2.0f, 0.1f, 0.8f, 5136.0f, {1, 2, 4, 8, 16, 32}, 64};
  for (const std::int64_t t : simd::targets()) {
    const simd::ForceTarget force(t);
    std::vector<float> out[4];
    std::vector<std::int32_t> fixed[3];
    for (auto& plane : out) plane.assign(kPadded, -1.0f);
    for (auto& plane : fixed) plane.assign(kPadded, -1);
    detail::projectPlanes(
        params,
        {in[0].data(), in[1].data(), in[2].data(), in[3].data(), out[0].data(), out[1].data(),
         out[2].data(), out[3].data(), fixed[0].data(), fixed[1].data(), fixed[2].data()},
        kPadded);
    constexpr std::size_t kStride = 8;  // as RasterVertex's 32 bytes
    std::vector<std::int32_t> projected(4 * (kCount + 1), 7);
    std::vector<float> raster(kStride * (kCount + 1), 7.0f);
    std::vector<std::uint8_t> codes(kCount + 1, 7);
    const detail::ProjectPlanes planes{in[0].data(), in[1].data(), in[2].data(), in[3].data(),
                                       nullptr,      nullptr,      nullptr,      nullptr,
                                       nullptr,      nullptr,      nullptr};
    detail::projectRecords(params, planes, kCount,
                           {projected.data(), raster.data(), kStride, codes.data()});
    std::size_t outside = 0, mismatches = 0;
    auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f); };
    for (std::size_t i = 0; i < kCount; ++i) {
      const std::int32_t code = fixed[2][i];
      outside += code != 0;
      mismatches += codes[i] != std::uint8_t(code);
      mismatches += projected[4 * i] != (code != 0 ? detail::kOutsideFx : fixed[0][i]);
      mismatches += projected[4 * i + 1] != fixed[1][i];
      mismatches += std::uint32_t(projected[4 * i + 2]) != bits(out[0][i]);
      mismatches += std::uint32_t(projected[4 * i + 3]) != bits(out[1][i]);
      for (int k = 0; k < 4; ++k) {
        mismatches += bits(raster[kStride * i + std::size_t(k)]) != bits(out[k][i]);
      }
      for (std::size_t k = 4; k < kStride; ++k) mismatches += raster[kStride * i + k] != 7.0f;
    }
    EXPECT_EQ(mismatches, 0u) << simd::targetName(t);
    EXPECT_GE(outside, 5u);
    EXPECT_EQ(codes[kCount], 7);  // past the count: untouched
    EXPECT_EQ(projected[4 * kCount], 7);
    EXPECT_EQ(raster[kStride * kCount], 7.0f);
  }
}

TEST(Raster, SharedEdgesCoverEachPixelExactlyOnce) {
  // A random triangulated fan around each interior point of a jittered grid: every pixel centre
  // inside the hull is covered exactly once, never twice.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(-0.45f, 0.45f);
  constexpr int n = 9, size = 64;
  std::vector<glm::vec2> pts;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      // Some points exactly on pixel centres and sub-pixel grid lines, to exercise ties.
      const float jx = border ? 0.0f : (i % 3 == 0 ? 0.5f : jitter(rng));
      const float jy = border ? 0.0f : (j % 3 == 0 ? 0.5f : jitter(rng));
      pts.emplace_back((float(i) + jx) * size / n, (float(j) + jy) * size / n);
    }
  }
  std::vector<int> count(size * size, 0);
  auto cover = [&](int a, int b, int c) {
    const std::int64_t x[3] = {toFixed(pts[a].x), toFixed(pts[b].x), toFixed(pts[c].x)};
    const std::int64_t y[3] = {toFixed(pts[a].y), toFixed(pts[b].y), toFixed(pts[c].y)};
    FixedTriangle t;
    bool flipped;
    if (!setupTriangle(x, y, t, flipped)) return;
    forEachCoveredPixel(t, 0, 0, size - 1, size - 1,
                        [&](int px, int py, auto, auto, auto) { ++count[py * size + px]; });
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if ((i + j) % 2) {
        cover(a, b, c), cover(a, c, d);
      } else {
        cover(a, b, d), cover(b, c, d);
      }
    }
  }
  for (int i = 0; i < size * size; ++i)
    ASSERT_EQ(count[i], 1) << "pixel " << i % size << "," << i / size;
}

// The row runs the rasterizer draws are exactly the pixels the per-pixel edge test covers, for
// random triangles of every size (to far beyond the rectangle) and rectangles cutting them.
TEST(Raster, CoveredRowsAreThePixelsTheEdgeTestCovers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int covered = 0, narrow = 0, wide = 0;
  const std::vector<std::int64_t> targets = simd::targets();
  ASSERT_FALSE(targets.empty());
  for (int i = 0; i < 3000; ++i) {
    const float scale = i % 3 == 0 ? 6.0f : i % 3 == 1 ? 70.0f : 3000.0f;
    std::int64_t x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      // Some vertices on pixel centres and sub-pixel lines, to exercise ties.
      const float fx = 32.0f + (unit(rng) - 0.5f) * scale, fy = 32.0f + (unit(rng) - 0.5f) * scale;
      x[k] = toFixed(i % 5 == 0 ? std::floor(fx) + 0.5f : fx);
      y[k] = toFixed(i % 7 == 0 ? std::floor(fy) + 0.5f : fy);
    }
    FixedTriangle t;
    bool flipped;
    if (!setupTriangle(x, y, t, flipped)) continue;
    const int x0 = int(unit(rng) * 40.0f), y0 = int(unit(rng) * 40.0f);
    const int x1 = x0 + int(unit(rng) * 40.0f), y1 = y0 + int(unit(rng) * 40.0f);
    std::vector<std::pair<int, int>> byPixel, byRow;
    forEachCoveredPixel(t, x0, y0, x1, y1,
                        [&](int px, int py, auto, auto, auto) { byPixel.emplace_back(px, py); });
    int lastRow = y0 - 1;
    forEachCoveredRow(t, x0, y0, x1, y1, [&](int py, int first, int last) {
      EXPECT_GT(py, lastRow);  // rows in order, each once
      EXPECT_LE(first, last);
      lastRow = py;
      for (int px = first; px <= last; ++px) byRow.emplace_back(px, py);
    });
    ASSERT_EQ(byRow, byPixel) << "triangle " << i;
    // coveredRuns (the SIMD kernels' form) stores the same runs, in the same order.
    std::vector<CoveredRun> runs(std::size_t(y1 - y0 + 1));
    const int n = coveredRuns(t, x0, y0, x1, y1, runs.data());
    std::vector<std::pair<int, int>> byRun;
    for (int r = 0; r < n; ++r) {
      for (int px = runs[r].first; px <= runs[r].last; ++px) byRun.emplace_back(px, runs[r].y);
    }
    ASSERT_EQ(byRun, byRow) << "triangle " << i;
    // And the span kernels' own form, on every SIMD target.
    for (const std::int64_t target : targets) {
      const simd::ForceTarget force(target);
      std::vector<CoveredRun> kernel(runs.size());
      ASSERT_EQ(detail::kernelCoveredRuns(t, x0, y0, x1, y1, kernel.data()), n)
          << simd::targetName(target) << " triangle " << i;
      for (int r = 0; r < n; ++r) {
        ASSERT_EQ(std::tie(kernel[r].y, kernel[r].first, kernel[r].last),
                  std::tie(runs[r].y, runs[r].first, runs[r].last))
            << simd::targetName(target) << " triangle " << i << " run " << r;
      }
    }
    int bx0 = x0, by0 = y0, bx1 = x1, by1 = y1;
    if (n > 0 && clampToBounds(t, bx0, by0, bx1, by1)) ++(bx1 - bx0 < 8 ? narrow : wide);
    covered += int(byPixel.size());
  }
  EXPECT_GT(covered, 100000);  // the rectangles do cut the triangles
  EXPECT_GT(narrow, 300);      // both of the kernel's ways
  EXPECT_GT(wide, 300);
}

// The narrow walk (coverage as bits, four rows at a time) visits exactly the pixels of the
// per-pixel edge test, in the same order and with the same edge values, for thin triangles of
// every height (one row to far past the rectangle), with vertices on pixel centres and sub-pixel
// lines (ties), and rectangles cutting them.
TEST(Raster, NarrowWalkVisitsThePixelsOfTheEdgeTest) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int tested = 0, covered = 0, small = 0;
  for (int i = 0; i < 20000; ++i) {
    const float width = i % 2 == 0 ? 1.5f : 3.9f;
    const float height = i % 4 == 0 ? 1.5f : i % 4 == 1 ? 5.0f : i % 4 == 2 ? 12.0f : 300.0f;
    std::int64_t x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      const float fx = 20.0f + unit(rng) * width, fy = 20.0f + (unit(rng) - 0.3f) * height;
      x[k] = toFixed(i % 5 == 0 ? std::floor(fx) + 0.5f : fx);
      y[k] = toFixed(i % 7 == 0 ? std::floor(fy) + 0.5f : fy);
    }
    FixedTriangle t;
    bool flipped;
    if (!setupTriangle(x, y, t, flipped) || t.maxX - t.minX >= 3) continue;
    ++tested;
    const int x0 = i % 3 == 0 ? 0 : 20 + int(unit(rng) * 3.0f);
    const int y0 = i % 3 == 0 ? 0 : 10 + int(unit(rng) * 20.0f);
    const int x1 = i % 3 == 0 ? 63 : x0 + int(unit(rng) * 3.0f);
    const int y1 = i % 3 == 0 ? 400 : y0 + int(unit(rng) * 30.0f);
    using Visit = std::tuple<int, int, std::int64_t, std::int64_t, std::int64_t>;
    std::vector<Visit> byPixel, narrow;
    forEachCoveredPixel(t, x0, y0, x1, y1, [&](int px, int py, auto e0, auto e1, auto e2) {
      byPixel.emplace_back(px, py, e0, e1, e2);
    });
    forEachCoveredPixelNarrow(t, x0, y0, x1, y1, [&](int px, int py, auto e0, auto e1, auto e2) {
      narrow.emplace_back(px, py, e0, e1, e2);
    });
    ASSERT_EQ(narrow, byPixel) << "triangle " << i;
    // A triangle with small bounds: the same visits from its coverage mask.
    if (hasSmallBounds(t)) {
      std::vector<Visit> masked;
      ASSERT_LT(coverageMask(t), 1u << 16);  // what a buffered triangle keeps of it
      forEachMaskedPixel(t, coverageMask(t), x0, y0, x1, y1,
                         [&](int px, int py, auto e0, auto e1, auto e2) {
                           masked.emplace_back(px, py, e0, e1, e2);
                         });
      ASSERT_EQ(masked, byPixel) << "triangle " << i;
      ++small;
    }
    covered += int(byPixel.size());
  }
  EXPECT_GT(tested, 5000);
  EXPECT_GT(covered, 20000);
  EXPECT_GT(small, 1000);
}

// Depth from the plane through the snapped vertices: a constant depth exactly, a sloped one within
// float rounding of the exact barycentric interpolation.
TEST(Raster, DepthPlaneInterpolatesTheSnappedVertices) {
  const std::int64_t x[3] = {toFixed(3.2f), toFixed(60.7f), toFixed(20.1f)};
  const std::int64_t y[3] = {toFixed(2.9f), toFixed(10.3f), toFixed(55.5f)};
  FixedTriangle t;
  bool flipped;
  ASSERT_TRUE(setupTriangle(x, y, t, flipped));
  const float flatZ[3] = {0.3f, 0.3f, 0.3f};
  const DepthPlane flat = depthPlane(t, flatZ, t.minX, t.minY);
  const float z[3] = {0.1f, 0.9f, 0.5f};
  const DepthPlane sloped = depthPlane(t, z, t.minX, t.minY);
  int pixels = 0;
  forEachCoveredPixel(
      t, 0, 0, 63, 63, [&](int px, int py, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
        ++pixels;
        EXPECT_EQ(depthAt(flat, px, py), 0.3f);
        const double a = double(t.area2);
        const double exact =
            (double(e0) * double(z[0]) + double(e1) * double(z[1]) + double(e2) * double(z[2])) / a;
        EXPECT_NEAR(depthAt(sloped, px, py), exact, 2e-7);
      });
  EXPECT_GT(pixels, 1000);
}

TEST(Raster, TopLeftRuleOwnsLeftAndBottomEdgesInWindowCoordinates) {
  // A 2×2-pixel square split along its diagonal, edges exactly through pixel centres.
  const float c[4][2] = {{0.5f, 0.5f}, {2.5f, 0.5f}, {2.5f, 2.5f}, {0.5f, 2.5f}};
  std::vector<int> count(9, 0);
  for (auto [a, b, d] : {std::array{0, 1, 2}, std::array{0, 2, 3}}) {
    const std::int64_t x[3] = {toFixed(c[a][0]), toFixed(c[b][0]), toFixed(c[d][0])};
    const std::int64_t y[3] = {toFixed(c[a][1]), toFixed(c[b][1]), toFixed(c[d][1])};
    FixedTriangle t;
    bool flipped;
    ASSERT_TRUE(setupTriangle(x, y, t, flipped));
    forEachCoveredPixel(t, 0, 0, 2, 2,
                        [&](int px, int py, auto, auto, auto) { ++count[py * 3 + px]; });
  }
  // Pixels (0..1, 0..1) centres at 0.5, 1.5 are inside or on the left/bottom edges; the right
  // (x = 2.5) and top (y = 2.5) edges do not own their centres.
  const std::vector<int> expected = {1, 1, 0, 1, 1, 0, 0, 0, 0};
  EXPECT_EQ(count, expected);
}

}  // namespace
}  // namespace lightlab::raster
