// Lines and points of the pipeline against Mesa llvmpipe (OSMesa): random 1-pixel segments and
// points, one per frame, drawn through OpenGL 1.x with identity matrices (window position given
// directly in NDC) and through Pipeline; covered pixels must agree, colours within 1/255.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "lightlab/raster/pipeline.h"
#include "osmesa_context.h"

namespace lightlab::raster {
namespace {

constexpr int kSize = 48;

struct Endpoint {
  glm::vec2 window{0.0f};  // GL window coordinates, y up
  float z = 0.0f;          // NDC depth
  float w = 1.0f;          // clip w: the clip position is (ndc, 1)·w
  glm::vec4 color{1.0f};
};

struct Viewport {
  int x = 0, y = 0, width = kSize, height = kSize;
};

glm::vec4 toClip(const Viewport& vp, const Endpoint& e) {
  const glm::vec4 ndc((e.window.x - float(vp.x)) / float(vp.width) * 2.0f - 1.0f,
                      (e.window.y - float(vp.y)) / float(vp.height) * 2.0f - 1.0f, e.z, 1.0f);
  return ndc * e.w;
}

struct Tally {
  std::size_t primitives = 0, coverageOurs = 0, coverageMesa = 0, coverageDiffs = 0,
              framesWithDiffs = 0, colorOver1 = 0, colorCompared = 0, colorExact = 0;
  int maxColorDiff = 0;
};

// Draws `frames` frames of `perFrame` primitives (2 endpoints for lines, 1 for points) both
// ways, with the depth test (GL_LESS) when `depth`, and tallies.
template <class Gen>
Tally compare(GLenum mode, bool flat, const Viewport& vp, int frames, Gen&& gen, int perFrame = 1,
              bool depth = false) {
  testing::OsMesaContext context(kSize, kSize);
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  glClearColor(0, 0, 0, 0);
  if (depth) glEnable(GL_DEPTH_TEST);

  Framebuffer fb(kSize, kSize);
  Pipeline pipeline(fb, {.threads = 1, .progress = {}});
  PipelineState state;
  state.viewport = {vp.x, vp.y, vp.width, vp.height};
  state.shadeMode = flat ? ShadeMode::Flat : ShadeMode::Smooth;
  state.depthTest = depth;
  pipeline.setState(state);

  Tally tally;
  const int perPrimitive = mode == GL_POINTS ? 1 : 2;
  const int count = perPrimitive * perFrame;
  for (int f = 0; f < frames; ++f) {
    std::vector<Endpoint> e(static_cast<std::size_t>(count));
    for (Endpoint& end : e) end = gen();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(mode);
    for (std::size_t k = 0; k < e.size(); ++k) {
      glColor4f(e[k].color.r, e[k].color.g, e[k].color.b, e[k].color.a);
      const glm::vec4 c = toClip(vp, e[k]);
      glVertex4f(c.x, c.y, c.z, c.w);
    }
    glEnd();
    glFinish();

    pipeline.clearColor(glm::vec4(0.0f));
    pipeline.clearDepth(1.0f);
    std::vector<PipelineVertex> v(e.size());
    for (std::size_t k = 0; k < e.size(); ++k) {
      v[k].clip = toClip(vp, e[k]);
      v[k].front = v[k].back = e[k].color;
    }
    for (std::size_t k = 0; k < v.size(); k += std::size_t(perPrimitive)) {
      if (mode == GL_POINTS) {
        pipeline.point(v[k]);
      } else {
        pipeline.line(v[k], v[k + 1]);
      }
    }
    const Framebuffer& ours = pipeline.framebuffer();
    tally.primitives += std::size_t(perFrame);
    std::size_t diffs = 0;
    for (std::size_t p = 0; p < ours.color.size(); ++p) {
      const unsigned char* m = &context.pixels()[4 * p];
      const bool inOurs = ours.color[p].a != 0, inMesa = m[3] != 0;
      tally.coverageOurs += inOurs;
      tally.coverageMesa += inMesa;
      if (inOurs != inMesa) {
        ++diffs;
        if (std::getenv("LIGHTLAB_LINE_DEBUG") != nullptr) {
          fmt::print("frame {} pixel ({}, {}) ours {} mesa {}: ({}, {}) → ({}, {})\n", f, p % kSize,
                     p / kSize, inOurs, inMesa, e[0].window.x, e[0].window.y, e.back().window.x,
                     e.back().window.y);
        }
        continue;
      }
      if (!inOurs) continue;
      ++tally.colorCompared;
      int worst = 0;
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int(ours.color[p][k]) - m[k]));
      tally.maxColorDiff = std::max(tally.maxColorDiff, worst);
      tally.colorOver1 += worst > 1;
      tally.colorExact += worst == 0;
    }
    tally.coverageDiffs += diffs;
    tally.framesWithDiffs += diffs > 0;
  }
  fmt::print(
      "{} {}: {} primitives, covered pixels ours {} mesa {}, {} differ ({} frames), colour max "
      "{}/255, {} of {} over 1/255, {} exact\n",
      mode == GL_POINTS ? "points" : "lines", flat ? "flat" : "smooth", tally.primitives,
      tally.coverageOurs, tally.coverageMesa, tally.coverageDiffs, tally.framesWithDiffs,
      tally.maxColorDiff, tally.colorOver1, tally.colorCompared, tally.colorExact);
  return tally;
}

// Window positions: mostly random floats, a quarter on the half-pixel grid (ties), within
// [lo, hi]².
struct EndpointGen {
  std::mt19937 rng;
  float lo, hi;
  bool perspective = false;  // random clip w in [0.25, 4]
  Endpoint operator()() {
    std::uniform_real_distribution<float> pos(lo, hi), unit(0.0f, 1.0f);
    Endpoint e;
    e.window = {pos(rng), pos(rng)};
    if (unit(rng) < 0.25f) e.window = glm::round(e.window * 2.0f) * 0.5f;
    e.z = unit(rng) * 1.8f - 0.9f;
    e.color = {unit(rng), unit(rng), unit(rng), 1.0f};
    if (perspective) e.w = std::exp2(unit(rng) * 4.0f - 2.0f);
    return e;
  }
};

void expectMatch(const Tally& t) {
  EXPECT_GT(t.coverageMesa, 0u);
  EXPECT_EQ(t.coverageDiffs, 0u);
  EXPECT_LE(t.maxColorDiff, 1);
}

TEST(PipelineMesa, LinesInsideTheWindow) {
  expectMatch(compare(GL_LINES, false, {}, 3000, EndpointGen{std::mt19937(1), 0.0f, kSize}));
}

TEST(PipelineMesa, FlatLinesTakeTheSecondVertex) {
  expectMatch(compare(GL_LINES, true, {}, 1000, EndpointGen{std::mt19937(2), 0.0f, kSize}));
}

TEST(PipelineMesa, LinesCrossingTheWindowEdges) {
  expectMatch(compare(GL_LINES, false, {}, 2000,
                      EndpointGen{std::mt19937(3), -0.5f * kSize, 1.5f * kSize}));
}

TEST(PipelineMesa, LinesInAnOffsetViewport) {
  expectMatch(
      compare(GL_LINES, false, {7, 5, 29, 33}, 2000, EndpointGen{std::mt19937(4), 0.0f, kSize}));
}

TEST(PipelineMesa, ShortLines) {
  std::mt19937 rng(5);
  EndpointGen base{std::mt19937(6), 2.0f, kSize - 2.0f};
  bool first = true;
  Endpoint previous;
  // Segments under three pixels long, where the diamond-exit rule decides most pixels.
  auto gen = [&] {
    Endpoint e = base();
    if (!first) {
      std::uniform_real_distribution<float> d(-2.5f, 2.5f);
      e.window = previous.window + glm::vec2(d(rng), d(rng));
      if (d(rng) < -1.25f) e.window = glm::round(e.window * 2.0f) * 0.5f;
    }
    previous = e;
    first = !first;
    return e;
  };
  expectMatch(compare(GL_LINES, false, {}, 3000, gen));
}

TEST(PipelineMesa, PerspectiveLinesInterpolateWithOneOverW) {
  expectMatch(compare(GL_LINES, false, {}, 2000,
                      EndpointGen{std::mt19937(12), -0.25f * kSize, 1.25f * kSize, true}));
}

TEST(PipelineMesa, LinesUnderTheDepthTest) {
  // Eight crossing segments a frame: the depth along each line decides which one shows.
  expectMatch(
      compare(GL_LINES, false, {}, 500, EndpointGen{std::mt19937(9), 0.0f, kSize}, 8, true));
}

TEST(PipelineMesa, PointsUnderTheDepthTest) {
  expectMatch(compare(GL_POINTS, false, {}, 200, EndpointGen{std::mt19937(10), 0.0f, kSize / 4.0f},
                      32, true));
}

TEST(PipelineMesa, PointsInsideTheWindow) {
  expectMatch(compare(GL_POINTS, false, {}, 2000, EndpointGen{std::mt19937(7), 0.0f, kSize}));
}

TEST(PipelineMesa, PointsInAnOffsetViewport) {
  expectMatch(
      compare(GL_POINTS, false, {9, 4, 23, 31}, 2000, EndpointGen{std::mt19937(8), 0.0f, kSize}));
}

}  // namespace
}  // namespace lightlab::raster
