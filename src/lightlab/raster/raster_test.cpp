#include "lightlab/raster/raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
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
#include "lightlab/raster/clusters.h"
#include "lightlab/raster/project.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/stage.h"
#include "lightlab/raster/test_shapes.h"
#include "lightlab/raster/texture.h"
#include "lightlab/raster/transform.h"

namespace lightlab::raster {
namespace {

using testing::sphereScene;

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

TEST(Raster, OutputIsIdenticalForAnyThreadCount) {
  for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    const Scene s = sphereScene(shading, 150);  // several tiles, partial ones at the border
    const Image one = render(s, {.threads = 1, .progress = {}});
    for (int threads : {2, 3, 8})
      EXPECT_EQ(render(s, {.threads = threads, .progress = {}}), one) << threads << " threads";
  }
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
    std::vector<float> raster(kStride * (kCount + 1), 7.0f), clip(4 * (kCount + 1), 7.0f);
    std::vector<std::uint8_t> codes(kCount + 1, 7);
    const detail::ProjectPlanes planes{in[0].data(), in[1].data(), in[2].data(), in[3].data(),
                                       nullptr,      nullptr,      nullptr,      nullptr,
                                       nullptr,      nullptr,      nullptr};
    detail::projectRecords(params, planes, kCount,
                           {projected.data(), raster.data(), kStride, codes.data(), clip.data()});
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
        mismatches += bits(clip[4 * i + std::size_t(k)]) != bits(in[k][i]);
      }
      for (std::size_t k = 4; k < kStride; ++k) mismatches += raster[kStride * i + k] != 7.0f;
    }
    EXPECT_EQ(mismatches, 0u) << simd::targetName(t);
    EXPECT_GE(outside, 5u);
    EXPECT_EQ(codes[kCount], 7);  // past the count: untouched
    EXPECT_EQ(projected[4 * kCount], 7);
    EXPECT_EQ(raster[kStride * kCount], 7.0f);
    EXPECT_EQ(clip[4 * kCount], 7.0f);
  }
}

// Objects under rotation, non-uniform and uniform scale, with GL_NORMALIZE and
// GL_RESCALE_NORMAL on and off, lit per vertex and per pixel (which reads the eye-space
// position and normal of every vertex): the SIMD vertex transform gives the image of the
// one-vertex glm code, bit for bit, on every SIMD target.
TEST(Raster, SimdTransformEqualsTheOneVertexTransform) {
  for (const Shading shading : {Shading::Gouraud, Shading::Phong}) {
    for (const bool normalize : {false, true}) {
      for (const bool rescale : {false, true}) {
        Scene s = sphereScene(shading, 120);
        s.raster.normalize = normalize;
        s.raster.rescaleNormal = rescale;
        s.objects[0].mesh = testing::uvSphere(1.0f, 23, 13);  // 336 vertices: a partial batch
        s.objects[0].worldFromObject =
            glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-0.3f, 0.1f, 0.0f)),
                                   0.6f, glm::vec3(1.0f, 1.0f, 0.0f)),
                       glm::vec3(0.9f, 0.5f, 0.7f));
        Object small = s.objects[0];
        small.worldFromObject = glm::scale(
            glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, -0.4f, 0.8f)), glm::vec3(0.35f));
        s.objects.push_back(small);
        const Image reference = render(s, {.threads = 2, .progress = {}, .simd = false});
        std::size_t lit = 0;
        for (const glm::u8vec4& p : reference.pixels()) lit += p.r + p.g + p.b > 0;
        EXPECT_GT(lit, reference.pixels().size() / 4);
        for (const std::int64_t t : simd::targets()) {
          const simd::ForceTarget force(t);
          EXPECT_EQ(render(s, {.threads = 2, .progress = {}, .simd = true}), reference)
              << simd::targetName(t) << " shading " << int(shading) << " normalize " << normalize
              << " rescale " << rescale;
        }
      }
    }
  }
}

// Thirty objects: whole objects go to the threads (each transforms, stages and lights its own),
// and the image is the one thread's, bit for bit, under every shading model.
TEST(Raster, ManyObjectsRenderTheSameForAnyThreadCount) {
  for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Interpolated}) {
    Scene s = sphereScene(shading, 160);
    const Object sphere = s.objects[0];
    s.objects.clear();
    for (int i = 0; i < 30; ++i) {
      Object o = sphere;
      o.worldFromObject =
          glm::scale(glm::translate(glm::mat4(1.0f),
                                    glm::vec3(float(i % 6) * 0.45f - 1.1f,
                                              float(i / 6) * 0.45f - 0.9f, 0.1f * float(i % 3))),
                     glm::vec3(0.3f));
      o.front.setDiffuse(glm::vec4(float(i % 5) * 0.2f, 0.5f, 1.0f - float(i % 4) * 0.2f, 1.0f));
      s.objects.push_back(o);
    }
    s.raster.cull = shading == Shading::Gouraud ? CullMode::Back : CullMode::None;
    const Image one = render(s, {.threads = 1, .progress = {}});
    std::size_t lit = 0;
    for (const glm::u8vec4& p : one.pixels()) lit += p.r + p.g + p.b > 0;
    EXPECT_GT(lit, one.pixels().size() / 4);
    for (int threads : {2, 3, 8}) {
      EXPECT_EQ(render(s, {.threads = threads, .progress = {}}), one)
          << threads << " threads, shading " << int(shading);
    }
  }
}

// Cluster culling skips only triangles that the pipeline drops: with and without it, the same
// colour and depth bits, the same triangles drawn and fragments shaded — over closed and open
// meshes, mirrored transforms, cameras inside objects and through the near plane, orthographic
// views, every culling mode and front face, every shading model, one thread and two.
TEST(Raster, ClusterCullingChangesNoPixel) {
  std::mt19937 rng(20261215);
  auto uniform = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const std::vector<std::shared_ptr<const Mesh>> meshes = {
      std::make_shared<const Mesh>(uvSphere(0.8f, 64, 32)),
      std::make_shared<const Mesh>(torus(0.3f, 0.9f, 48, 24)),
      std::make_shared<const Mesh>(teapot(1.0f, 10)),
      std::make_shared<const Mesh>(planeGrid(2.0f, 2.0f, 24, 24)),
      std::make_shared<const Mesh>(cylinder(0.5f, 1.5f, 48, 8))};
  std::size_t skipped = 0, in = 0;
  for (int trial = 0; trial < 36; ++trial) {
    Scene s = sphereScene(Shading(pick(4)), 96);
    s.width = 120 + pick(80);
    s.height = 80 + pick(60);
    s.objects.clear();
    for (int k = 0; k < 6; ++k) {
      Object o;
      o.mesh = meshes[std::size_t(pick(int(meshes.size())))];
      glm::mat4 m = glm::translate(
          glm::mat4(1.0f),
          glm::vec3(uniform(-2.5f, 2.5f), uniform(-2.0f, 2.0f), uniform(-3.0f, 1.0f)));
      m = glm::rotate(m, uniform(0.0f, 6.3f),
                      glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(0.1f, 1))));
      const float mirror = pick(4) == 0 ? -1.0f : 1.0f;  // a reflection turns the winding around
      m = glm::scale(
          m, glm::vec3(mirror * uniform(0.4f, 1.5f), uniform(0.4f, 1.5f), uniform(0.4f, 1.5f)));
      o.worldFromObject = m;
      s.objects.push_back(o);
    }
    // Sometimes from inside an object, or close enough that the near plane cuts through.
    const float distance = trial % 5 == 0 ? uniform(0.0f, 1.0f) : uniform(1.5f, 9.0f);
    const glm::vec3 eye =
        distance * glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(0.2f, 1)));
    s.camera.viewFromWorld =
        glm::lookAt(eye, glm::vec3(uniform(-1, 1), uniform(-1, 1), 0.0f), glm::vec3(0, 1, 0));
    s.camera.fovyDegrees = uniform(20.0f, 100.0f);
    s.camera.nearPlane = uniform(0.05f, 1.5f);
    s.camera.farPlane = s.camera.nearPlane + uniform(2.0f, 20.0f);
    if (trial % 7 == 3) {
      s.camera.projection = Projection::Orthographic;
      s.camera.orthoHalfHeight = uniform(1.0f, 4.0f);
    }
    const CullMode culls[] = {CullMode::Back, CullMode::Back, CullMode::Front, CullMode::None,
                              CullMode::FrontAndBack};
    s.raster.cull = culls[pick(5)];
    s.raster.frontFace = pick(3) == 0 ? FrontFace::Clockwise : FrontFace::CounterClockwise;
    s.lighting.model.twoSide = pick(2) == 0;
    for (int threads : {1, 2}) {
      Renderer culling({.threads = threads, .progress = {}, .simd = true, .cullClusters = true});
      Renderer all({.threads = threads, .progress = {}, .simd = true, .cullClusters = false});
      RenderStats a, b;
      const Framebuffer& fa = culling.render(s, &a);
      const Framebuffer& fb = all.render(s, &b);
      const auto what = fmt::format("trial {}, {} threads", trial, threads);
      EXPECT_TRUE(fa.color == fb.color) << what;
      EXPECT_TRUE(fa.depth == fb.depth) << what;
      EXPECT_EQ(a.trianglesDrawn, b.trianglesDrawn) << what;
      EXPECT_EQ(a.fragmentsShaded, b.fragmentsShaded) << what;
      EXPECT_EQ(b.trianglesSkipped, 0u);
      skipped += a.trianglesSkipped;
      in += a.trianglesIn;
    }
  }
  // It does cull: a good share of these scenes' triangles face away or lie outside the view.
  EXPECT_GT(skipped, in / 10);
}

// A flat grid turned almost edge-on, facing away by a hair, far from the window's origin: the
// pipeline's float area calls a few of its slivers front-facing and draws them, so a cluster
// test without its rounding margin would skip what the pipeline draws (it did, here, with the
// margin set to zero: 11 triangles at a 0.003 tilt).
TEST(Raster, ClusterCullingLeavesTheSliversTheFloatAreaDraws) {
  for (const float tilt : {0.01f, 0.003f, 0.001f, 0.0003f, 0.0001f}) {
    Scene s;
    s.width = s.height = 2048;
    const glm::vec3 eye(0, 0, 5), centre(2.5f, 2.5f, 0.0f);
    s.camera.viewFromWorld = glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
    s.camera.fovyDegrees = 60.0f;
    s.camera.nearPlane = 0.5f;
    s.camera.farPlane = 20.0f;
    s.raster.cull = CullMode::Back;
    s.lighting.lights[0].setEnabled(true);
    // planeGrid's normal +y becomes n: perpendicular to the line of sight, then tilted away.
    const glm::vec3 toEye = glm::normalize(eye - centre);
    const glm::vec3 n =
        glm::normalize(glm::normalize(glm::cross(toEye, glm::vec3(1, 0, 0))) + tilt * toEye);
    const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(t, 0.0f);
    m[1] = glm::vec4(n, 0.0f);
    m[2] = glm::vec4(-glm::cross(t, n), 0.0f);
    m[3] = glm::vec4(centre, 1.0f);
    Object o;
    o.mesh = std::make_shared<const Mesh>(planeGrid(1.0f, 1.0f, 64, 64));
    o.worldFromObject = m;
    s.objects.push_back(o);
    RenderStats a, b;
    const Image culled =
        render(s, {.threads = 1, .progress = {}, .simd = true, .cullClusters = true}, &a);
    const Image all =
        render(s, {.threads = 1, .progress = {}, .simd = true, .cullClusters = false}, &b);
    EXPECT_EQ(a.trianglesDrawn, b.trianglesDrawn) << "tilt " << tilt;
    EXPECT_EQ(culled, all) << "tilt " << tilt;
  }
}

// On the benchmark's kind of scene, a grid of spheres, a quarter or more of the triangles are
// skipped before the vertex stage, and the image is the one without.
TEST(Raster, ClusterCullingSkipsTheBackOfASphereGrid) {
  Scene s = sphereScene(Shading::Gouraud, 96);
  s.width = 480;
  s.height = 270;
  s.raster.cull = CullMode::Back;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 22), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 45.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 60.0f;
  const auto mesh = std::make_shared<const Mesh>(uvSphere(0.9f, 64, 32));
  s.objects.clear();
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      Object o;
      o.mesh = mesh;
      o.worldFromObject = glm::translate(
          glm::mat4(1.0f), glm::vec3((float(i) - 4.5f) * 3.2f, (float(j) - 4.5f) * 1.8f, 0.0f));
      s.objects.push_back(o);
    }
  }
  for (int threads : {1, 2}) {
    RenderStats a, b;
    const Image culled =
        render(s, {.threads = threads, .progress = {}, .simd = true, .cullClusters = true}, &a);
    const Image all =
        render(s, {.threads = threads, .progress = {}, .simd = true, .cullClusters = false}, &b);
    EXPECT_EQ(culled, all);
    EXPECT_EQ(a.trianglesDrawn, b.trianglesDrawn);
    EXPECT_GT(a.trianglesSkipped, a.trianglesIn / 4) << threads << " threads";
  }
}

// A mesh changed in place between frames is culled by its new positions (the clusters of a
// mesh are rebuilt when its positions or indices change).
TEST(Raster, ClusterCullingFollowsAMeshChangedInPlace) {
  Scene s = sphereScene(Shading::Gouraud, 128);
  s.raster.cull = CullMode::Back;
  auto mesh = std::make_shared<Mesh>(uvSphere(1.0f, 64, 32));
  s.objects[0].mesh = mesh;
  Renderer culling({.threads = 2, .progress = {}, .simd = true, .cullClusters = true});
  RenderStats before;
  culling.render(s, &before);
  EXPECT_GT(before.trianglesSkipped, 0u);
  // Mirrored through the origin: the back of the sphere now faces the eye (with inverted
  // winding, what was culled is drawn).
  for (glm::vec3& p : mesh->positions) p = -p;
  for (glm::vec3& n : mesh->normals) n = -n;
  RenderStats after, reference;
  const Image image = culling.render(s, &after).toImage();
  const Image expected =
      render(s, {.threads = 2, .progress = {}, .simd = true, .cullClusters = false}, &reference);
  EXPECT_EQ(image, expected);
  EXPECT_EQ(after.trianglesDrawn, reference.trianglesDrawn);
}

TEST(Raster, FacingQuadHasTheAnalyticColour) {
  // A square filling the view, light 0 along +z, default material: 0.2·0.2 + 0.8 = 0.84 grey.
  Scene s;
  s.width = s.height = 16;
  s.camera.projection = Projection::Orthographic;
  s.camera.nearPlane = -1.0f;
  s.camera.farPlane = 1.0f;
  s.lighting.lights[0].setEnabled(true);
  Object o;
  o.mesh = testing::grid(1.0f, 2);
  s.objects.push_back(o);
  for (Shading shading : {Shading::Flat, Shading::Interpolated, Shading::Gouraud, Shading::Phong}) {
    s.shading = shading;
    const Image img = render(s);
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x) {
        ASSERT_EQ(img.at(x, y), glm::u8vec4(214, 214, 214, 255)) << x << "," << y;  // 0.84·255
      }
    }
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
  int covered = 0;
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
    covered += int(byPixel.size());
  }
  EXPECT_GT(covered, 100000);  // the rectangles do cut the triangles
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

TEST(Raster, NearPlaneClippingKeepsVisiblePixels) {
  // A floor grid running from behind the camera to far ahead: clipped at the near plane, the
  // visible part still reaches the bottom of the image.
  Scene s;
  s.width = s.height = 64;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0, 1, -1), glm::vec3(0, 1, 0));
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(glm::vec4(0, 1, 0, 0));
  Object o;
  o.mesh = testing::grid(20.0f, 4);
  o.worldFromObject = glm::rotate(glm::mat4(1.0f), -glm::half_pi<float>(), glm::vec3(1, 0, 0));
  s.objects.push_back(o);
  const Image img = render(s);
  EXPECT_NE(img.at(32, 63), glm::u8vec4(0, 0, 0, 255)) << "floor under the camera is drawn";
  EXPECT_EQ(img.at(32, 0), glm::u8vec4(0, 0, 0, 255)) << "sky stays clear";
}

TEST(Raster, BadInputIsRejectedOrDefined) {
  Scene s = sphereScene(Shading::Gouraud, 32);
  s.width = 0;
  EXPECT_THROW(
      {
        try {
          render(s);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "scene width = 0 is invalid: expected [1, 16384]");
          throw;
        }
      },
      std::invalid_argument);
  s = sphereScene(Shading::Gouraud, 32);
  auto bad = std::make_shared<Mesh>(*s.objects[0].mesh);
  bad->indices.push_back(999999);
  bad->indices.push_back(0);
  bad->indices.push_back(1);
  s.objects[0].mesh = bad;
  EXPECT_THROW(render(s), std::invalid_argument);
  // NaN positions and zero normals: a defined picture, no crash.
  s = sphereScene(Shading::Phong, 32);
  auto odd = std::make_shared<Mesh>(*s.objects[0].mesh);
  odd->positions[5] = glm::vec3(std::nanf(""), 0, 0);
  odd->normals[7] = glm::vec3(0);
  s.objects[0].mesh = odd;
  const Image img = render(s);
  EXPECT_EQ(img.width(), 32);
  // An empty scene is the clear colour.
  Scene empty;
  empty.width = empty.height = 8;
  empty.clearColor = glm::vec4(0, 0, 1, 1);
  EXPECT_EQ(render(empty).at(3, 3), glm::u8vec4(0, 0, 255, 255));
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

// Golden images of the four shading models on a coarse and a fine sphere (tests/golden/raster,
// 96×96). Flat, interpolated and Gouraud are also held equal to Mesa by tests/mesa; the golden
// files catch any change, Phong included. After an intended change, regenerate with
// LIGHTLAB_UPDATE_GOLDEN=1 and review every updated picture before committing it:
//   LIGHTLAB_UPDATE_GOLDEN=1 build/release/src/lightlab/raster/raster_test
//   --gtest_filter='RasterGolden*'
TEST(RasterGolden, ShadingModelsOnCoarseAndFineSpheres) {
  const bool update = std::getenv("LIGHTLAB_UPDATE_GOLDEN") != nullptr;
  // The README's picture: the eight images in a 4 × 2 sheet (docs/gallery/shading-models.png).
  Image sheet(4 * 96, 2 * 96);
  int column = 0;
  for (auto [shading, name] :
       {std::pair{Shading::Flat, "flat"}, std::pair{Shading::Interpolated, "interpolated"},
        std::pair{Shading::Gouraud, "gouraud"}, std::pair{Shading::Phong, "phong"}}) {
    for (auto [slices, stacks, res] : {std::tuple{10, 5, "coarse"}, std::tuple{48, 24, "fine"}}) {
      Scene s = sphereScene(shading, 96);
      s.objects[0].mesh = testing::uvSphere(1.0f, slices, stacks);
      const Image img = render(s);
      const int row = std::string_view(res) == "coarse" ? 0 : 1;
      for (int y = 0; y < 96; ++y) {
        for (int x = 0; x < 96; ++x) sheet.at(column * 96 + x, row * 96 + y) = img.at(x, y);
      }
      const std::filesystem::path path =
          std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / fmt::format("{}_{}.png", name, res);
      if (update) {
        writePng(img, path);
        continue;
      }
      ASSERT_TRUE(std::filesystem::exists(path))
          << path << " missing: run with LIGHTLAB_UPDATE_GOLDEN=1";
      const Image golden = readPng(path);
      EXPECT_TRUE(img == golden) << path << ": " << describe(compareImages(img, golden, 0));
    }
    ++column;
  }
  const std::filesystem::path sheetPath = LIGHTLAB_GALLERY_DIR "/shading-models.png";
  if (update) {
    writePng(sheet, sheetPath);
  } else {
    EXPECT_TRUE(readPng(sheetPath) == sheet) << sheetPath << " is stale: regenerate it";
  }
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

// Random meshes with hostile values (NaN, ±Inf, 1e30, zero-area and enormous triangles, zero
// normals), random shading, culling, textures and thread counts: render must return an image of
// the right size and never crash. Bounded in time (≤ 4 s, or LIGHTLAB_FUZZ_SECONDS); the CI runs
// it under ASan and UBSan. Replay with LIGHTLAB_FUZZ_SEED.
TEST(RasterFuzz, RandomHostileMeshesNeverCrash) {
  const char* seedEnv = std::getenv("LIGHTLAB_FUZZ_SEED");
  const char* secondsEnv = std::getenv("LIGHTLAB_FUZZ_SECONDS");
  const unsigned seed = seedEnv != nullptr ? unsigned(std::strtoul(seedEnv, nullptr, 10)) : 1213u;
  const double seconds = secondsEnv != nullptr ? std::atof(secondsEnv) : 4.0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto value = [&]() -> float {
    switch (pick(12)) {
      case 0:
        return std::numeric_limits<float>::quiet_NaN();
      case 1:
        return std::numeric_limits<float>::infinity();
      case 2:
        return -std::numeric_limits<float>::infinity();
      case 3:
        return 1e30f * u(rng);
      case 4:
        return 0.0f;
      case 5:
        return 1e4f * u(rng);
      default:
        return 3.0f * u(rng);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  int iterations = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
             seconds &&
         iterations < 20000) {
    ++iterations;
    Scene s;
    s.width = 1 + pick(48);
    s.height = 1 + pick(48);
    s.shading = Shading(pick(4));
    s.raster.cull = CullMode(pick(4));
    s.raster.depthFunc = DepthFunc(pick(8));
    s.lighting.model.twoSide = pick(2) != 0;
    s.lighting.lights[0].setEnabled(true);
    s.lighting.lights[1].setEnabled(pick(2) != 0);
    s.lighting.lights[1].setPosition(glm::vec4(u(rng), u(rng), u(rng), float(pick(2))));
    s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    s.camera.projection = Projection(pick(2));
    auto m = std::make_shared<Mesh>();
    const int n = pick(200);
    for (int i = 0; i < n; ++i) {
      m->positions.emplace_back(value(), value(), value());
      m->normals.emplace_back(value(), value(), value());
      m->texcoords.emplace_back(value(), value());
    }
    if (n > 0) {
      for (int i = pick(600); i > 0; --i) m->indices.push_back(std::uint32_t(pick(n)));
      m->indices.resize(m->indices.size() / 3 * 3);
    }
    Object o;
    o.mesh = m;
    if (pick(3) == 0) {
      o.texture = std::make_shared<Texture>(checkerTexture(4, 2, {255, 0, 0, 255}, {0, 0, 255, 0}));
      o.texEnv = TexEnvMode(pick(3));
    }
    s.objects.push_back(o);
    const Image img = render(s, {.threads = 1 + pick(3), .progress = {}});
    ASSERT_EQ(img.width(), s.width) << "iteration " << iterations << ", seed " << seed;
    ASSERT_EQ(img.height(), s.height);
  }
  std::printf("fuzzed %d random scenes in %.1f s (seed %u)\n", iterations,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              seed);
  EXPECT_GT(iterations, 10);
}

TEST(Raster, OversizedAndEnormousInput) {
  Scene s = sphereScene(Shading::Gouraud, 16);
  s.height = 16385;
  EXPECT_THROW(render(s), std::invalid_argument);
  // A huge triangle covering the view: clipped to the guard band, every pixel lit.
  s = sphereScene(Shading::Gouraud, 16);
  auto m = std::make_shared<Mesh>();
  m->positions = {{-1e5f, -1e5f, 0}, {1e5f, -1e5f, 0}, {0, 1e5f, 0}};
  m->normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m->indices = {0, 1, 2};
  s.objects[0].mesh = m;
  const Image img = render(s);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x)
      ASSERT_NE(img.at(x, y), glm::u8vec4(0, 0, 0, 255)) << x << "," << y;
  }
  // Near float's limit the clipped vertices lose all precision (as in any float pipeline): the
  // result is whatever survives clipping, but defined — no overflow in the fixed-point setup.
  m = std::make_shared<Mesh>(*m);
  m->positions = {{-1e30f, -1e30f, 0}, {1e30f, -1e30f, 0}, {0, 1e30f, 0}};
  s.objects[0].mesh = m;
  EXPECT_EQ(render(s).width(), 16);
  // Zero-area triangles draw nothing.
  m = std::make_shared<Mesh>(*m);
  m->positions = {{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
  s.objects[0].mesh = m;
  RenderStats stats;
  render(s, {}, &stats);
  EXPECT_EQ(stats.trianglesIn, 1u);
  EXPECT_EQ(stats.trianglesDrawn, 0u);
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

TEST(Raster, ProgressReportsEveryTileOnce) {
  const Scene s = sphereScene(Shading::Gouraud, 150);  // 3 × 3 tiles
  std::vector<int> seen;
  int total = 0;
  render(s, {.threads = 2, .progress = [&](int done, int all) {
               seen.push_back(done);
               total = all;
             }});
  EXPECT_EQ(total, 9);
  ASSERT_EQ(seen.size(), 9u);
  std::sort(seen.begin(), seen.end());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(seen[std::size_t(i)], i + 1);
}

}  // namespace
}  // namespace lightlab::raster
