// Shadow maps: the depth passes against analytic depths, and the lookup's visibility against the
// shadows geometry predicts (directional, spot and point lights), the bias (no acne), PCF and
// PCSS, and maps kept between frames.
#include "lightlab/render/shadows.h"

#include <algorithm>

#include <cmath>
#include <functional>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/lighting/simd.h"
#include "lightlab/render/render.h"
#include "lightlab/render/test_shapes.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::raster {
namespace {

// A camera above the origin looking down (slightly tilted so that "up" is defined), lights
// placed in world space; objects added by the tests.
Scene topScene() {
  Scene s;
  s.width = s.height = 128;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 12, 0.5f), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 30.0f;
  return s;
}

Object floorPlane(float half = 4.0f) {
  Object o;
  o.mesh = std::make_shared<const Mesh>(planeGrid(2 * half, 2 * half, 8, 8));
  return o;
}

Object sphereAt(const glm::vec3& c, float r) {
  Object o;
  o.mesh = testing::uvSphere(r, 64, 32);
  o.worldFromObject = glm::translate(glm::mat4(1.0f), c);
  return o;
}

void addLight(Scene& s, const glm::vec4& position, std::optional<glm::vec3> spot = std::nullopt,
              float cutoff = 180.0f) {
  const std::size_t i = s.lightPlacements.size();
  if (s.lighting.lights.size() <= i) s.lighting.lights.resize(i + 1);
  Light& l = s.lighting.lights[i];
  l.setEnabled(true);
  l.setPosition(position);
  if (spot) {
    l.setSpotDirection(*spot);
    l.setSpotCutoff(cutoff);
  }
  s.lightPlacements.push_back({LightSpace::World, 0, true, spot.has_value()});
}

ShadowRequest requestFor(const Scene& s, int size = 512, ShadowFilterParams f = {}) {
  ShadowRequest r;
  for (std::size_t i = 0; i < s.lightPlacements.size(); ++i) r.lights.push_back({true, size, f});
  return r;
}

struct Shadows {
  Framebuffer fb{1, 1};
  Pipeline workers{fb};
  ShadowMaps maps;
  std::shared_ptr<const ShadowFrame> frame;
  Scene scene;
  ShadowStats stats;

  void update(const Scene& s, const ShadowRequest& r) {
    scene = s;
    frame = maps.update(s, eyeLighting(s), r, workers, &stats);
  }
  // Light i's visibility at world point p on a surface of world normal n.
  float visibility(std::size_t i, const glm::vec3& p, const glm::vec3& n = {0, 1, 0}) const {
    const glm::mat4& v = scene.camera.viewFromWorld;
    return shadowVisibility(frame->lights[i], glm::vec3(v * glm::vec4(p, 1.0f)),
                            glm::normalize(glm::mat3(v) * n));
  }
};

// Counts the points of a grid over the floor [−h, h]² where `expected` (0 or 1, or −1: not
// checked) differs from the visibility rounded to 0 or 1.
int mismatches(const Shadows& sh, std::size_t light, float h, int n,
               const std::function<int(glm::vec2)>& expected, int* checked = nullptr) {
  int bad = 0, seen = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const glm::vec2 q(-h + 2 * h * (float(i) + 0.5f) / float(n),
                        -h + 2 * h * (float(j) + 0.5f) / float(n));
      const int e = expected(q);
      if (e < 0) continue;
      ++seen;
      const float v = sh.visibility(light, glm::vec3(q.x, 0.0f, q.y));
      if ((v >= 0.5f ? 1 : 0) != e) ++bad;
    }
  }
  if (checked != nullptr) *checked = seen;
  return bad;
}

TEST(ShadowMaps, DirectionalDepthMapOfTwoPlanesHasTheirAnalyticDepths) {
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  Object top = floorPlane(1.0f);
  top.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  s.objects.push_back(top);
  addLight(s, {0, 1, 0, 0});
  Shadows sh;
  sh.update(s, requestFor(s, 256));
  const LightShadowMap* m = sh.maps.map(0);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->views.size(), 1u);
  const ShadowView& v = m->views[0];
  // Each texel's centre, unprojected to the world, must lie on the plane its depth says.
  const glm::mat4 worldFromClip = glm::inverse(v.clipFromWorld);
  int onTop = 0, onFloor = 0;
  for (int j = 0; j < v.size; ++j) {
    for (int i = 0; i < v.size; ++i) {
      const float z = v.depth[std::size_t(j) * std::size_t(v.size) + std::size_t(i)];
      if (z >= 1.0f) continue;
      const glm::vec4 ndc((float(i) + 0.5f) / float(v.size) * 2 - 1,
                          (float(j) + 0.5f) / float(v.size) * 2 - 1, 2 * z - 1, 1);
      const glm::vec4 w = worldFromClip * ndc;
      const glm::vec3 p = glm::vec3(w) / w.w;
      const bool insideTop = std::abs(p.x) < 0.99f && std::abs(p.z) < 0.99f;
      const bool outsideTop = std::abs(p.x) > 1.01f || std::abs(p.z) > 1.01f;
      if (insideTop) {
        EXPECT_NEAR(p.y, 1.0f, 1e-4f) << i << "," << j;
        ++onTop;
      } else if (outsideTop) {
        EXPECT_NEAR(p.y, 0.0f, 1e-4f) << i << "," << j;
        ++onFloor;
      }
    }
  }
  // The map covers the floor (8 × 8) with the small plane's 2 × 2 in its middle: about 1/16.
  EXPECT_GT(onTop, v.size * v.size / 20);
  EXPECT_GT(onFloor, v.size * v.size / 2);
}

TEST(ShadowMaps, SpotDepthMapIsTheDistanceAlongItsAxis) {
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  addLight(s, {0, 4, 0, 1}, glm::vec3(0, -1, 0), 30.0f);
  Shadows sh;
  sh.update(s, requestFor(s, 128));
  const LightShadowMap* m = sh.maps.map(0);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->type, ShadowLightType::Spot);
  const ShadowView& v = m->views[0];
  // Every texel sees the floor at light depth 4 (the floor is perpendicular to the axis).
  int drawn = 0;
  for (float z : v.depth) {
    if (z >= 1.0f) continue;
    ++drawn;
    const float ndc = 2 * z - 1;
    EXPECT_NEAR(v.zB / (ndc - v.zA), 4.0f, 1e-3f);
  }
  EXPECT_EQ(drawn, v.size * v.size);  // the floor fills the cone's square
}

TEST(ShadowMaps, SphereOnAPlaneUnderADirectionalLightShadowsTheDiskBelowIt) {
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  s.objects.push_back(sphereAt({0, 1.5f, 0}, 0.5f));
  addLight(s, {0, 1, 0, 0});
  Shadows sh;
  ShadowFilterParams hard;
  hard.pcfSize = 1;
  sh.update(s, requestFor(s, 512, hard));
  // The shadow is the disk of radius 0.5 (the 64-gon's inscribed radius is 0.4994); the map's
  // texel is about 8/512 = 0.016: a band of ±0.03 (2 texels) around the edge is not checked.
  int checked = 0;
  const int bad = mismatches(
      sh, 0, 4.0f, 200,
      [](glm::vec2 q) {
        const float r = glm::length(q);
        return r < 0.47f ? 0 : r > 0.53f ? 1 : -1;
      },
      &checked);
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, 39000);
}

TEST(ShadowMaps, SphereUnderASpotLightShadowsItsCone) {
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  s.objects.push_back(sphereAt({0, 2, 0}, 0.5f));
  addLight(s, {0, 4, 0, 1}, glm::vec3(0, -1, 0), 45.0f);
  Shadows sh;
  ShadowFilterParams hard;
  hard.pcfSize = 1;
  sh.update(s, requestFor(s, 512, hard));
  ASSERT_EQ(sh.maps.map(0)->type, ShadowLightType::Spot);
  // The tangent cone from (0, 4, 0) to the sphere meets the floor at r = 4·tan(asin(0.5/2)) =
  // 1.0328. A texel at the floor is about 8/512 wide: ±0.04 is not checked.
  const float edge = 4.0f * std::tan(std::asin(0.25f));
  const int bad = mismatches(sh, 0, 3.0f, 200, [&](glm::vec2 q) {
    const float r = glm::length(q);
    return r < edge - 0.04f ? 0 : r > edge + 0.04f ? 1 : -1;
  });
  EXPECT_EQ(bad, 0);
}

TEST(ShadowMaps, PointLightCubeShadowsInEveryDirection) {
  // A light at the centre of a big sphere, with a small sphere 2 units away along each axis:
  // the big sphere is dark behind each small one, lit elsewhere.
  Scene s = topScene();
  Object room;
  room.mesh = std::make_shared<const Mesh>(uvSphere(6.0f, 96, 48));
  s.objects.push_back(room);
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& a : axes) s.objects.push_back(sphereAt(a * 2.0f, 0.4f));
  addLight(s, {0, 0, 0, 1});
  Shadows sh;
  sh.update(s, requestFor(s, 256));
  ASSERT_EQ(sh.maps.map(0)->type, ShadowLightType::Point);
  ASSERT_EQ(sh.maps.map(0)->views.size(), 6u);
  for (const glm::vec3& a : axes) {
    // On the room's wall (normal towards the light) behind the small sphere, and 30° off it.
    EXPECT_EQ(sh.visibility(0, a * 6.0f * 0.99f, -a), 0.0f) << a.x << a.y << a.z;
    const glm::vec3 side = glm::normalize(a + glm::vec3(a.y + a.z, a.x + a.z, a.x + a.y) * 0.58f);
    EXPECT_EQ(sh.visibility(0, side * 6.0f * 0.99f, -side), 1.0f) << a.x << a.y << a.z;
  }
  // Between the axes (the cube's corners and edges: where faces meet) nothing shadows.
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 d = glm::normalize(glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    EXPECT_EQ(sh.visibility(0, d * 6.0f * 0.99f, -d), 1.0f) << k;
  }
}

TEST(ShadowMaps, PcfAcrossACubeFaceEdgeReadsTheSceneBeyondIt) {
  // A point light at the origin, a floor at y = −1 and a blocker plane at y = −0.5 over z < 0:
  // the floor is in shadow exactly where z < 0. Near (1, −1, 0) the floor crosses the edge
  // between the cube's −y and +x faces (|x| = |y|), and the shadow's edge crosses it there. Each
  // face is a little wider than 90° (the PCF kernel's margin), so a 3 × 3 kernel at a point that
  // picks a face never leaves that face's map: its taps read the depths drawn beyond 45°, which
  // the neighbouring face would give. Outside ±2 texels of z = 0 the visibility is geometry's on
  // both faces; across the band it rises from 0 to 1 at the same place on both sides of the edge.
  Scene s = topScene();
  Object floor = floorPlane(3.0f);
  floor.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
  s.objects.push_back(floor);
  Object blocker;
  blocker.mesh = std::make_shared<const Mesh>(planeGrid(6, 3, 4, 4));
  blocker.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.5f, -1.5f));
  s.objects.push_back(blocker);
  addLight(s, {0, 0, 0, 1});
  Shadows sh;
  sh.update(s, requestFor(s, 512));
  ASSERT_EQ(sh.maps.map(0)->type, ShadowLightType::Point);
  const float texel = 2.0f / 512.0f * std::sqrt(2.0f);  // on the floor at 45°, per unit depth
  int checked = 0, wrong = 0;
  for (int j = 0; j <= 80; ++j) {
    for (int i = 0; i <= 80; ++i) {
      const glm::vec3 p(0.8f + 0.4f * float(i) / 80.0f, -1.0f, -0.2f + 0.4f * float(j) / 80.0f);
      if (std::abs(p.z) < 2.0f * texel) continue;
      ++checked;
      const float v = sh.visibility(0, p);
      if (v != (p.z > 0.0f ? 1.0f : 0.0f)) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0) << "of " << checked;
  // Where the visibility crosses 1/2 along z, just on either side of the face edge.
  for (float x : {1.0f - 1e-3f, 1.0f + 1e-3f, 1.0f - 0.01f, 1.0f + 0.01f}) {
    float prev = 0.0f, crossing = 1.0f;
    for (int j = 0; j <= 400; ++j) {
      const float z = -4.0f * texel + 8.0f * texel * float(j) / 400.0f;
      const float v = sh.visibility(0, {x, -1.0f, z});
      EXPECT_GE(v, prev) << x << " " << z;  // monotonic across the edge
      if (prev < 0.5f && v >= 0.5f) crossing = z;
      prev = v;
    }
    EXPECT_EQ(prev, 1.0f);
    EXPECT_LT(std::abs(crossing), texel) << x;
  }
}

TEST(ShadowMaps, NoAcneOnALitPlane) {
  // A plane facing the light with nothing above it: no point of it in shadow, for a light
  // straight above and for grazing ones, directional and spot.
  for (float elevation : {90.0f, 45.0f, 20.0f}) {
    Scene s = topScene();
    s.objects.push_back(floorPlane());
    const float e = glm::radians(elevation);
    addLight(s, {std::cos(e), std::sin(e), 0.3f * std::cos(e), 0});
    addLight(s, glm::vec4(glm::vec3(std::cos(e), std::sin(e), 0.0f) * 5.0f, 1.0f),
             glm::vec3(-std::cos(e), -std::sin(e), 0.0f), 60.0f);
    Shadows sh;
    sh.update(s, requestFor(s, 512));
    for (std::size_t light : {0u, 1u}) {
      int shadowed = 0;
      for (int j = 0; j < 150; ++j) {
        for (int i = 0; i < 150; ++i) {
          const glm::vec3 p(-3.9f + 7.8f * float(i) / 149.0f, 0.0f,
                            -3.9f + 7.8f * float(j) / 149.0f);
          if (sh.visibility(light, p) < 1.0f) ++shadowed;
        }
      }
      EXPECT_EQ(shadowed, 0) << "light " << light << " at " << elevation << "°";
    }
  }
}

TEST(ShadowMaps, PcfGivesIntermediateValuesAtTheEdgeOnly) {
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  s.objects.push_back(sphereAt({0, 1.5f, 0}, 0.5f));
  addLight(s, {0, 1, 0, 0});
  Shadows sh;
  ShadowFilterParams pcf;
  pcf.pcfSize = 5;
  sh.update(s, requestFor(s, 256, pcf));
  int partial = 0;
  for (int i = 0; i < 400; ++i) {
    const float r = 0.3f + 0.4f * float(i) / 399.0f;
    const float v = sh.visibility(0, {r, 0, 0});
    if (v > 0.0f && v < 1.0f) {
      ++partial;
      EXPECT_NEAR(r, 0.5f, 0.1f);  // 5 taps of 8/256: within 3 texels of the edge
    }
  }
  EXPECT_GT(partial, 10);
  EXPECT_EQ(sh.visibility(0, {0, 0, 0}), 0.0f);
  EXPECT_EQ(sh.visibility(0, {1, 0, 0}), 1.0f);
}

TEST(ShadowMaps, PcssPenumbraHasTheWidthOfSimilarTriangles) {
  // A plane of blockers at height 2 with a straight edge at x = 0, a spot light of radius R at
  // height 4 above the floor: the penumbra on the floor is 2R·(4 − 2)/2 = 2R wide (similar
  // triangles), centred on x = 0.
  auto penumbra = [](float radius) {
    Scene s = topScene();
    s.objects.push_back(floorPlane());
    Object half = floorPlane(1.5f);
    half.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(-1.5f, 2.0f, 0.0f));
    s.objects.push_back(half);
    addLight(s, {0, 4, 0, 1}, glm::vec3(0, -1, 0), 45.0f);
    Shadows sh;
    ShadowFilterParams f;
    f.pcss = true;
    f.radius = radius;
    sh.update(s, requestFor(s, 512, f));
    float first = 10, last = -10;
    for (int i = 0; i <= 800; ++i) {
      const float x = -1.0f + 2.0f * float(i) / 800.0f;
      const float v = sh.visibility(0, {x, 0, 0.3f});
      if (v > 0.02f && v < 0.98f) first = std::min(first, x), last = std::max(last, x);
    }
    return glm::vec2(first, last);
  };
  for (float radius : {0.05f, 0.2f}) {
    const glm::vec2 p = penumbra(radius);
    // Within a fifth of the width plus two texels (8·tan 45°/512 at the floor ≈ 0.016 each).
    EXPECT_NEAR(p.y - p.x, 2 * radius, 0.4f * radius + 0.03f) << radius;
    EXPECT_NEAR((p.x + p.y) / 2, 0.0f, 0.2f * radius + 0.03f) << radius;
  }
}

TEST(ShadowMaps, PcssSeesOnlyTheLightsPartOnTheReceiversSideAndNoBlockerBesideIt) {
  // A 2-unit box on the floor and a point light of radius R = 0.5 high above it, its centre 0.1
  // in front of the box's +z face: the face sees the fraction (R + 0.1) / (2R) = 0.6 of the
  // sphere (the rest is behind its plane) and nothing in front of it blocks any of that. Before
  // the receiver-side and horizon tests the box's own top counted as a blocker (visibility from
  // 0.25 to 1 in bands across the face) and no part of the light was behind the plane (1).
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  Object box;
  box.mesh = std::make_shared<const Mesh>(cube(2.0f));
  box.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  s.objects.push_back(box);
  addLight(s, {0, 5, 1.1f, 1});
  // A second light far to the +x side: a floor point just beside the box's +x face sees all of
  // it (every ray from the point to the sphere leaves the box behind), though the face stands on
  // the light's side of the floor, nearer the light than the floor around it in the map (before
  // the cone test: 0.75 at some of them).
  addLight(s, {3, 5, 0, 1});
  ShadowFilterParams f;
  f.pcss = true;
  f.radius = 0.5f;
  Shadows sh;
  sh.update(s, requestFor(s, 1024, f));
  float lo = 1, hi = 0;
  for (int j = 0; j < 15; ++j) {
    for (int i = 0; i < 17; ++i) {
      const glm::vec3 p(-0.8f + 0.1f * float(i), 0.3f + 0.1f * float(j), 1.0f);
      const float v = sh.visibility(0, p, {0, 0, 1});
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  EXPECT_NEAR(lo, 0.6f, 0.02f);
  EXPECT_NEAR(hi, 0.6f, 0.02f);
  for (int k = 0; k < 20; ++k) {
    const glm::vec3 p(1.02f, 0.0f, -0.95f + 0.1f * float(k));
    EXPECT_EQ(sh.visibility(1, p), 1.0f) << "floor at z = " << p.z << ", beside the box";
  }
}

TEST(ShadowMaps, BatchLookupInSimdLanesEqualsTheOnePointLookup) {
  // The floor's points under a sphere, lit by a directional, a spot and a point light, with 1, 3
  // and 4 taps: the SIMD lookup gives the one-point lookup's visibility, but where a tap's
  // comparison ties (another rounding, and the plane's slope found at another of its points): at
  // most two taps, at few points.
  for (int taps : {1, 3, 4}) {
    Scene s = topScene();
    s.objects.push_back(floorPlane());
    s.objects.push_back(sphereAt({0, 1.5f, 0}, 0.5f));
    addLight(s, {0.3f, 1, 0.2f, 0});
    addLight(s, {0.5f, 4, 0, 1}, glm::vec3(-0.1f, -1, 0), 45.0f);
    addLight(s, {-1, 3, 0.5f, 1});
    Shadows sh;
    ShadowFilterParams f;
    f.pcfSize = taps;
    sh.update(s, requestFor(s, 256, f));
    const glm::mat4& view = s.camera.viewFromWorld;
    std::vector<float> x, y, z;
    for (int j = 0; j < 60; ++j) {
      for (int i = 0; i < 61; ++i) {
        const glm::vec3 e(view * glm::vec4(-3 + 6 * float(i) / 60, 0, -3 + 6 * float(j) / 59, 1));
        x.push_back(e.x), y.push_back(e.y), z.push_back(e.z);
      }
    }
    const glm::vec3 n = glm::mat3(view) * glm::vec3(0, 1, 0);
    for (std::size_t light = 0; light < 3; ++light) {
      ShadowFragments fr;
      fr.count = x.size();
      fr.x = x.data(), fr.y = y.data(), fr.z = z.data();
      std::vector<float> batch(x.size());
      shadowVisibilities(sh.frame->lights[light], fr, n, batch.data());
      int differ = 0, partial = 0;
      for (std::size_t k = 0; k < x.size(); ++k) {
        const float one = shadowVisibility(sh.frame->lights[light], {x[k], y[k], z[k]}, n);
        partial += one > 0.0f && one < 1.0f;
        if (batch[k] != one) {
          ++differ;
          EXPECT_NEAR(batch[k], one, 2.001f / float(taps * taps)) << light << " " << k;
        }
      }
      EXPECT_LE(differ, int(x.size()) / 200) << "light " << light << ", " << taps << " taps";
      if (taps > 1) {
        EXPECT_GT(partial, 10) << light;
      }
    }
  }
}

TEST(ShadowMaps, KeptBetweenFramesUnlessTheirLightOrCastersChange) {
  Scene s = topScene();
  s.objects.push_back(floorPlane());
  s.objects.push_back(sphereAt({0, 1.5f, 0}, 0.5f));
  addLight(s, {0, 4, 0, 1}, glm::vec3(0, -1, 0), 45.0f);
  addLight(s, {2, 3, 0, 1});
  Shadows sh;
  const ShadowRequest r = requestFor(s, 128);
  sh.update(s, r);
  EXPECT_EQ(sh.stats.viewsDrawn, 7u);  // a spot and a cube
  sh.update(s, r);
  EXPECT_EQ(sh.stats.viewsDrawn, 0u);
  EXPECT_EQ(sh.stats.viewsKept, 7u);
  // Dragging the spot light redraws its map alone.
  s.lighting.lights[0].setPosition({0.5f, 4, 0, 1});
  sh.update(s, r);
  EXPECT_EQ(sh.stats.viewsDrawn, 1u);
  // Moving a caster redraws every map.
  s.objects[1].worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 1.5f, 0));
  sh.update(s, r);
  EXPECT_EQ(sh.stats.viewsDrawn, 7u);
  // Moving the camera keeps maps that do not depend on the view.
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(3, 10, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  sh.update(s, r);
  EXPECT_EQ(sh.stats.viewsDrawn, 0u);
  EXPECT_EQ(sh.visibility(0, {0.2f, 0, 0}), 0.0f);  // under the moved sphere, from the new view
}

TEST(ShadowMaps, DirectionalCascadesForADeepView) {
  EXPECT_EQ(automaticCascades(1.0f, 10.0f), 1);
  EXPECT_EQ(automaticCascades(1.0f, 100.0f), 2);
  EXPECT_EQ(automaticCascades(0.1f, 1000.0f), 4);
  // A long floor seen from one end: the map is split, nearer cascades finer.
  Scene s;
  s.width = s.height = 128;
  s.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0, 0.5f, -10), glm::vec3(0, 1, 0));
  s.camera.nearPlane = 0.1f;
  s.camera.farPlane = 500.0f;
  Object longFloor;
  longFloor.mesh = std::make_shared<const Mesh>(planeGrid(20, 400, 4, 80));
  longFloor.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -199));
  s.objects.push_back(longFloor);
  s.objects.push_back(sphereAt({0, 1.0f, -5}, 0.5f));
  addLight(s, {0, 1, 0, 0});
  Shadows sh;
  sh.update(s, requestFor(s, 256));
  const LightShadowMap* m = sh.maps.map(0);
  ASSERT_GE(m->views.size(), 2u);
  for (std::size_t k = 1; k < m->views.size(); ++k) {
    EXPECT_LT(m->views[k - 1].texel, m->views[k].texel);
  }
  EXPECT_EQ(sh.visibility(0, {0, 0, -5}), 0.0f);
  EXPECT_EQ(sh.visibility(0, {1, 0, -5}), 1.0f);
}

// A wide floor with spheres on it seen from a low camera near one corner: the view sees a part of
// the casters' box, so the directional light's map is fitted to the view.
Scene stableCascadeScene(const glm::vec3& eye, const glm::vec3& centre) {
  Scene s = topScene();
  s.camera.viewFromWorld = glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 60.0f;
  s.objects.push_back(floorPlane(20.0f));
  for (int k = 0; k < 5; ++k)
    s.objects.push_back(sphereAt({-14.0f + 2.5f * float(k), 0.6f, -14.0f}, 0.5f));
  addLight(s, {0.3f, 1, 0.4f, 0});
  return s;
}

TEST(ShadowMaps, CascadesMoveInWholeTexelsAsTheCameraMoves) {
  // The camera moved by fractions of a texel, and turned a little: each cascade keeps its size,
  // and its bounds move by whole texels of the light's view (its texel grid stays where it was).
  const glm::vec3 eye(-17, 2, -8), centre(-12, 0, -15);
  const Scene s0 = stableCascadeScene(eye, centre);
  Shadows sh;
  sh.update(s0, requestFor(s0, 512));
  const LightShadowMap a = *sh.maps.map(0);
  ASSERT_GE(a.views.size(), 1u);
  const float texel = a.views[0].texel;
  ASSERT_LT(texel * 512.0f, 30.0f);  // fitted to the view: smaller than the casters' 40 × 40
  for (int step = 1; step <= 6; ++step) {
    const glm::vec3 move = glm::vec3(0.31f, 0.07f, -0.23f) * (texel * float(step));
    const glm::vec3 turn = glm::vec3(0.0f, 0.0f, 0.002f * float(step));
    Scene s1 = s0;
    s1.camera.viewFromWorld = glm::lookAt(eye + move, centre + move + turn, glm::vec3(0, 1, 0));
    sh.update(s1, requestFor(s1, 512));
    const LightShadowMap& b = *sh.maps.map(0);
    ASSERT_EQ(b.views.size(), a.views.size());
    for (std::size_t k = 0; k < a.views.size(); ++k) {
      EXPECT_EQ(b.views[k].texel, a.views[k].texel) << step << " " << k;
      // The shift of the view's origin in its texels: whole.
      const glm::vec4 o0 = a.views[k].clipFromWorld * glm::vec4(0, 0, 0, 1);
      const glm::vec4 o1 = b.views[k].clipFromWorld * glm::vec4(0, 0, 0, 1);
      for (int c = 0; c < 2; ++c) {
        const float texels = (o1[c] - o0[c]) * 0.5f * 512.0f;
        EXPECT_NEAR(texels, std::round(texels), 2e-3f) << step << " " << k << " " << c;
      }
    }
  }
}

TEST(ShadowMaps, SubTexelCameraMovesKeepTheMapsAndTheShadows) {
  // The camera moved 0.3 texels at a time, 10 times: a view is redrawn only when its snapped
  // square moved by a whole texel (or after 3 moves of 0.3, at most), and the floor's visibility
  // around the spheres' shadows stays what it was (but for a tap whose comparison ties in
  // another eye space's rounding, or a depth a moved pass rounds otherwise).
  const glm::vec3 eye(-17, 2, -8), centre(-12, 0, -15);
  const Scene s0 = stableCascadeScene(eye, centre);
  Shadows sh;
  sh.update(s0, requestFor(s0, 512));
  const std::size_t views = sh.maps.map(0)->views.size();
  const float texel = sh.maps.map(0)->views[0].texel;
  auto sample = [&] {
    std::vector<float> v;
    for (int j = 0; j < 100; ++j) {
      for (int i = 0; i < 100; ++i) {
        v.push_back(sh.visibility(
            0, {-15.0f + 12.0f * float(i) / 99.0f, 0.0f, -16.0f + 4.0f * float(j) / 99.0f}));
      }
    }
    return v;
  };
  const std::vector<float> before = sample();
  int partial = 0;
  for (float v : before) partial += v > 0.0f && v < 1.0f;
  ASSERT_GT(partial, 50);
  std::size_t drawn = 0;
  for (int step = 1; step <= 10; ++step) {
    const glm::vec3 move = glm::vec3(0.3f, 0.0f, 0.2f) * (texel * float(step));
    Scene s1 = s0;  // the same casters
    s1.camera.viewFromWorld = glm::lookAt(eye + move, centre + move, glm::vec3(0, 1, 0));
    sh.update(s1, requestFor(s1, 512));
    drawn += sh.stats.viewsDrawn;
    const std::vector<float> after = sample();
    int differ = 0;
    for (std::size_t k = 0; k < before.size(); ++k) differ += before[k] != after[k];
    EXPECT_LE(differ, partial / 50) << "step " << step << ": of " << partial << " in penumbrae";
  }
  EXPECT_LE(drawn, 4 * views) << "of " << 10 * views;
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

// The renderer with shadow maps, against geometry: a sphere above a floor seen from straight
// above (orthographic: each pixel is a floor point), lit by a directional or a spot light. A floor
// pixel is in shadow when the ray from its point to the light passes through the sphere; there it
// must show the floor without the light's diffuse and specular terms (a render with them zero),
// elsewhere the floor as without shadows. Pixels whose point lies within `band` world units of the
// shadow's edge are counted apart.
struct ShadowCase {
  Scene scene;
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  std::optional<glm::vec3> lightPosition;  // spot; else directional
  glm::vec3 towardLight{0.0f};
};

ShadowCase shadowCase(Shading shading, bool spot) {
  ShadowCase c;
  Scene& s = c.scene;
  s.width = s.height = 160;
  s.shading = shading;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 10, 0), glm::vec3(0), glm::vec3(0, 0, -1));
  s.camera.projection = Projection::Orthographic;
  s.camera.orthoHalfHeight = 3.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 20.0f;
  s.lighting.model.setAmbient(glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
  Object floor;
  floor.mesh = std::make_shared<const Mesh>(planeGrid(8, 8, 16, 16));
  // (No colour saturates: where a vertex's would, the shares, interpolated unclamped, differ
  // from Gouraud's clamped colours.)
  floor.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1));
  floor.front.setSpecular(glm::vec4(0.2f, 0.2f, 0.2f, 1));
  floor.front.setShininess(10.0f);
  s.objects.push_back(floor);
  c.centre = {0.3f, 1.2f, 0.2f};
  c.radius = 0.5f;
  s.objects.push_back(sphereAt(c.centre, c.radius));
  if (spot) {
    c.lightPosition = glm::vec3(1.0f, 3.5f, -0.5f);
    addLight(s, glm::vec4(*c.lightPosition, 1.0f), glm::vec3(-0.3f, -1.0f, 0.2f), 50.0f);
  } else {
    c.towardLight = glm::normalize(glm::vec3(1.0f, 1.2f, 0.3f));
    addLight(s, glm::vec4(c.towardLight, 0.0f));
  }
  s.shadows.mode = ShadowMode::Map;
  s.shadows.mapSize = 1024;
  s.shadows.filter = ShadowFilter::None;
  return c;
}

struct Tally {
  int shadowed = 0, lit = 0, wrong = 0, edgeWrong = 0, edge = 0, edgeOtherSide = 0;
};

Tally check(const ShadowCase& c, float band) {
  Scene withShadows = c.scene;
  Scene noShadows = c.scene;
  noShadows.shadows.mode = ShadowMode::Off;
  Scene dark = noShadows;  // the light's ambient term alone
  dark.lighting.lights[0].setDiffuse(glm::vec4(0, 0, 0, 1));
  dark.lighting.lights[0].setSpecular(glm::vec4(0, 0, 0, 1));
  const Image on = render(withShadows), off = render(noShadows), none = render(dark);
  const Scene& s = c.scene;
  const glm::mat4 clipFromWorld =
      s.camera.clipFromView(float(s.width) / float(s.height)) * s.camera.viewFromWorld;
  const glm::mat4 worldFromClip = glm::inverse(clipFromWorld);
  Tally t;
  // Gouraud colours and the shares' sum may round to the next 8-bit step.
  const int tolerance = s.shading == Shading::Phong ? 0 : 1;
  auto near = [&](glm::u8vec4 a, glm::u8vec4 b) {
    return std::abs(int(a.r) - int(b.r)) <= tolerance &&
           std::abs(int(a.g) - int(b.g)) <= tolerance && std::abs(int(a.b) - int(b.b)) <= tolerance;
  };
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      // The floor point under pixel (x, y) (image rows top first).
      const glm::vec4 ndc(2 * (float(x) + 0.5f) / float(s.width) - 1,
                          1 - 2 * (float(y) + 0.5f) / float(s.height), 0, 1);
      const glm::vec4 w = worldFromClip * ndc;
      const glm::vec3 q(w.x / w.w, 0.0f, w.z / w.w);
      // Not the sphere itself (seen from above) and not the floor's edge.
      if (glm::length(glm::vec2(q.x - c.centre.x, q.z - c.centre.z)) < c.radius + 0.05f) continue;
      if (std::abs(q.x) > 3.9f || std::abs(q.z) > 3.9f) continue;
      // The ray towards the light and its closest approach to the sphere's centre.
      const glm::vec3 d = c.lightPosition ? glm::normalize(*c.lightPosition - q) : c.towardLight;
      const float along = glm::dot(c.centre - q, d);
      const float miss = along > 0.0f ? glm::length(c.centre - q - along * d) : 1e9f;
      const glm::u8vec4 got = on.at(x, y);
      if (std::abs(miss - c.radius) < band) {
        // Within the band: either colour may be right; counted against the exact side.
        ++t.edge;
        if (!near(got, off.at(x, y)) && !near(got, none.at(x, y))) ++t.edgeWrong;
        if (!near(got, miss < c.radius ? none.at(x, y) : off.at(x, y))) ++t.edgeOtherSide;
        continue;
      }
      const bool inShadow = miss < c.radius;
      (inShadow ? t.shadowed : t.lit) += 1;
      if (!near(got, inShadow ? none.at(x, y) : off.at(x, y))) ++t.wrong;
    }
  }
  return t;
}

TEST(ShadowedRender, SphereShadowOnTheFloorIsWhereGeometryPutsIt) {
  // A pixel is 6/160 = 0.0375 world units; the map's texel about 0.01 (directional) to 0.015
  // (spot): pixels within 0.04 of the exact edge (about one pixel) are not judged, the rest must
  // all be right.
  for (const bool spot : {false, true}) {
    for (const Shading shading :
         {Shading::Phong, Shading::Gouraud, Shading::Interpolated, Shading::Flat}) {
      const Tally t = check(shadowCase(shading, spot), 0.04f);
      const char* what = spot ? "spot" : "directional";
      std::printf(
          "%s %s: %d shadowed, %d lit right; of %d within 0.04 of the edge, %d on the "
          "other side\n",
          what, std::string(nameOf(kShadingNames, shading)).c_str(), t.shadowed, t.lit, t.edge,
          t.edgeOtherSide);
      EXPECT_EQ(t.wrong, 0) << what << " shading " << int(shading);
      EXPECT_EQ(t.edgeWrong, 0) << what << " shading " << int(shading);
      EXPECT_GT(t.shadowed, 500) << what;
      EXPECT_GT(t.lit, 10000) << what;
      EXPECT_LT(t.edge, 600) << what;
    }
  }
}

TEST(ShadowedRender, ShadowsOffDrawsTodaysPicture) {
  // "off", and "map" with every light's own mode off, draw the local model.
  ShadowCase c = shadowCase(Shading::Phong, false);
  Scene off = c.scene;
  off.shadows.mode = ShadowMode::Off;
  Scene perLightOff = c.scene;
  perLightOff.lightShadows.resize(1);
  perLightOff.lightShadows[0].mode = ShadowMode::Off;
  const Image a = render(off), b = render(perLightOff);
  EXPECT_TRUE(std::equal(a.pixels().begin(), a.pixels().end(), b.pixels().begin()));
  RenderStats stats;
  render(c.scene, {}, &stats);
  EXPECT_EQ(stats.shadowViewsDrawn, 1u);
}

TEST(ShadowedRender, SameBitsOnEverySimdTargetWithoutSimdAndForAnyThreadCount) {
  // The default scene with shadow maps for its three lights (a directional map, a cube, a spot
  // map), Phong and Gouraud: one picture on every SIMD target, with the one-pixel path, and for 1
  // and 3 threads.
  for (const Shading shading : {Shading::Phong, Shading::Gouraud}) {
    Scene s = defaultScene();
    s.width = 160;
    s.height = 120;
    s.shading = shading;
    s.shadows.mode = ShadowMode::Map;
    s.shadows.mapSize = 256;
    const Image reference = render(s, {.threads = 2, .progress = {}});
    for (const std::int64_t target : simd::targets()) {
      const simd::ForceTarget force(target);
      for (const int threads : {1, 3}) {
        for (const bool useSimd : {true, false}) {
          const Image img = render(s, {.threads = threads, .progress = {}, .simd = useSimd});
          EXPECT_TRUE(
              std::equal(img.pixels().begin(), img.pixels().end(), reference.pixels().begin()))
              << simd::targetName(target) << " " << threads << " threads, simd " << useSimd
              << ", shading " << int(shading);
        }
      }
    }
  }
}

}  // namespace
}  // namespace lightlab::raster
