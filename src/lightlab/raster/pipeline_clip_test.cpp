// User clip planes (PipelineState::clipPlanes, clip.cpp): what each primitive keeps, by
// geometry — half-spaces of a full-screen quad, flat pieces, lines cut and lines parallel to a
// plane outside it, points — and that a disabled plane changes nothing.
#include "lightlab/raster/pipeline.h"

#include <gtest/gtest.h>

#include "lightlab/raster/pipeline_test.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

int covered(const Framebuffer& fb) {
  int n = 0;
  for (const glm::u8vec4& c : fb.color) n += c.a != 0;
  return n;
}

TEST(PipelineClipPlanes, AQuadKeepsTheHalfSpacesOfTheEnabledPlanes) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.clipPlanes[0] = {1.0f, 0.0f, 0.0f, 0.0f};   // x ≥ 0: columns 8–15
  s.clipPlanes[5] = {0.0f, -1.0f, 0.0f, 0.5f};  // y ≤ 0.5: rows 0–11
  s.clipPlanes[3] = {0.0f, 1.0f, 0.0f, 0.0f};   // not enabled
  s.clipPlaneMask = 0b100001;
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kRed);
  const Framebuffer& out = p.framebuffer();
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(pixel(out, x, y).a != 0, x >= 8 && y < 12) << x << ", " << y;
    }
  }
}

TEST(PipelineClipPlanes, FlatPiecesShowTheProvokingVertex) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.shadeMode = ShadeMode::Flat;
  s.clipPlanes[2] = {-1.0f, 0.0f, 0.0f, 0.25f};  // x ≤ 0.25: the provoking vertex is cut off
  s.clipPlaneMask = 0b100;
  p.setState(s);
  p.triangle(at(-1, -1, 0, kRed), at(1, -1, 0, kGreen), at(1, 1, 0, kBlue), 2);
  const Framebuffer& out = p.framebuffer();
  EXPECT_GT(covered(out), 20);
  for (const glm::u8vec4& c : out.color) {
    if (c.a != 0) {
      EXPECT_EQ(c, glm::u8vec4(0, 0, 255, 255));
    }
  }
}

TEST(PipelineClipPlanes, LinesAreCutAndLinesOutsideAreDropped) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.clipPlanes[1] = {0.0f, 1.0f, 0.0f, 0.0f};   // y ≥ 0
  s.clipPlanes[4] = {-1.0f, 0.0f, 0.0f, 0.0f};  // x ≤ 0
  s.clipPlaneMask = 0b10010;
  s.shadeMode = ShadeMode::Flat;
  p.setState(s);
  // Parallel to y = 0 and below it: both ends outside one plane at the same distance.
  p.line(at(-1, -0.5f, 0, kRed), at(1, -0.5f, 0, kRed));
  // Along row 10's centre, cut at x = 0: columns 0–7, blue (the second vertex provokes).
  p.line(at(-1, 5.0f / 16.0f, 0, kRed), at(1, 5.0f / 16.0f, 0, kBlue));
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(covered(out), 8);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(pixel(out, x, 10), glm::u8vec4(0, 0, 255, 255)) << x;
}

TEST(PipelineClipPlanes, PointsAreKeptOrDroppedWhole) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.clipPlanes[7] = {0.0f, 0.0f, 1.0f, 0.0f};  // z ≥ 0
  s.clipPlaneMask = 0b10000000;
  p.setState(s);
  p.point(at(0.1f, 0.1f, -0.5f, kRed));
  p.point(at(-0.4f, -0.4f, 0.5f, kGreen));  // window (4.8, 4.8)
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(covered(out), 1);
  EXPECT_EQ(pixel(out, 4, 4), glm::u8vec4(0, 255, 0, 255));
}

TEST(PipelineClipPlanes, PlanesNotEnabledChangeNothing) {
  Framebuffer a(24, 24), b(24, 24);
  Pipeline pa(a), pb(b);
  PipelineState s = stateFor(a);
  pa.setState(s);
  for (glm::vec4& plane : s.clipPlanes) plane = {1.0f, -1.0f, 0.5f, -2.0f};  // all outside
  pb.setState(s);
  for (Pipeline* p : {&pa, &pb}) {
    p->triangle(at(-0.9f, -0.8f, 0, kRed), at(0.7f, -0.2f, 0, kGreen), at(0.1f, 0.9f, 0, kBlue));
    p->line(at(-1, 0.3f, 0, kRed), at(1, -0.6f, 0, kBlue));
    p->point(at(0.5f, 0.5f, 0, kGreen));
  }
  EXPECT_TRUE(pa.framebuffer().color == pb.framebuffer().color);
}

}  // namespace
}  // namespace lightlab::raster
