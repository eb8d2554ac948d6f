// The ray tracer beyond the local model, against geometry: a sphere's shadow on a plane (hard
// and soft), the reflection of a known point in a mirror, Snell's lateral shift through a slab;
// antialiasing and the progressive renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/render/render.h"
#include "lightlab/render/test_shapes.h"
#include "lightlab/trace/trace.h"

namespace lightlab::trace {
namespace {

constexpr float kPi = 3.14159265f;

// A 128² top-down orthographic view of a grey floor (y = 0, facing +y, 4 × 4 units) under a
// sphere of radius 0.5 at (0, 1, 0); light 0 in world space, its ambient black, global ambient
// 0.2: a shadowed floor pixel is 0.2 · 0.2 grey.
Scene shadowScene(Shading shading, glm::vec4 lightWorld) {
  Scene s;
  s.width = s.height = 128;
  s.shading = shading;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 6, 0), glm::vec3(0), glm::vec3(0, 0, -1));
  s.camera.projection = Projection::Orthographic;
  s.camera.orthoHalfHeight = 2.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 10.0f;
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(lightWorld);
  s.lightPlacements = {LightPlacement{LightSpace::World}};
  Object floor;
  floor.mesh = testing::grid(2.0f, 16);
  floor.worldFromObject = glm::rotate(glm::mat4(1.0f), -kPi / 2, glm::vec3(1, 0, 0));
  floor.front.setAmbient(glm::vec4(0.2f, 0.2f, 0.2f, 1));
  floor.front.setDiffuse(glm::vec4(0.8f, 0.8f, 0.8f, 1));
  floor.front.setSpecular(glm::vec4(0, 0, 0, 1));
  s.objects.push_back(floor);
  Object ball;
  ball.mesh = testing::uvSphere(0.5f, 32, 16);
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  s.objects.push_back(ball);
  s.shadows.mode = ShadowMode::Ray;
  return s;
}

// The floor point under pixel (x, y) (top row 0) of shadowScene's view.
glm::vec3 floorPoint(int x, int y) {
  const float u = (float(x) + 0.5f) / 128.0f, v = (float(y) + 0.5f) / 128.0f;
  return {-2.0f + 4.0f * u, 0.0f, -2.0f + 4.0f * v};
}

// Distance from c to the segment (or, unbounded, the ray) from q toward `light`.
float distanceToPath(glm::vec3 c, glm::vec3 q, glm::vec4 light) {
  const glm::vec3 d = light.w == 0.0f ? glm::normalize(glm::vec3(light)) : glm::vec3(light) - q;
  float t = glm::dot(c - q, d) / glm::dot(d, d);
  t = std::max(t, 0.0f);
  if (light.w != 0.0f) t = std::min(t, 1.0f);
  return glm::length(q + t * d - c);
}

// Every channel within 1/255 (the shares' sum runs in another order than shade()'s).
::testing::AssertionResult near(glm::u8vec4 a, glm::u8vec4 b) {
  const glm::ivec4 d = glm::abs(glm::ivec4(a) - glm::ivec4(b));
  if (std::max({d.r, d.g, d.b, d.a}) <= 1) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << int(a.r) << ", " << int(a.g) << ", " << int(a.b) << ") vs (" << int(b.r) << ", "
         << int(b.g) << ", " << int(b.b) << ")";
}

struct ShadowCount {
  int shadowed = 0, lit = 0;
};

// Every floor pixel well inside the geometric shadow (the path to the light passes within
// r − margin of the sphere's centre) has the colour of the scene without the light; every one
// well outside it (beyond r + margin) the colour of the scene without shadows.
ShadowCount expectShadowFromGeometry(const Scene& s, glm::vec4 light, float margin) {
  const Image traced = render(s);
  Scene unlit = s;
  unlit.lighting.lights[0].setEnabled(false);
  Scene unshadowed = s;
  unshadowed.shadows.mode = ShadowMode::Off;
  const Image dark = render(unlit), bright = render(unshadowed);
  ShadowCount n;
  const glm::vec3 centre(0, 1, 0);
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const glm::vec3 q = floorPoint(x, y);
      if (std::hypot(q.x, q.z) < 0.5f + 0.05f) continue;  // the sphere seen from above
      const float d = distanceToPath(centre, q, light);
      if (d < 0.5f - margin) {
        ++n.shadowed;
        EXPECT_TRUE(near(traced.at(x, y), dark.at(x, y))) << "in the shadow at " << x << ", " << y;
      } else if (d > 0.5f + margin) {
        ++n.lit;
        EXPECT_TRUE(near(traced.at(x, y), bright.at(x, y))) << "lit at " << x << ", " << y;
      }
    }
  }
  return n;
}

TEST(TraceShadows, HardShadowOfASphereOnAPlaneFollowsTheGeometry) {
  // Margin: one pixel (4/128 units) over the 32-slice sphere's flattening (r·(1 − cos(π/32))).
  const float margin = 4.0f / 128.0f + 0.5f * (1.0f - std::cos(kPi / 32.0f));
  for (Shading shading : {Shading::Phong, Shading::Gouraud, Shading::Flat}) {
    for (glm::vec4 light : {glm::vec4(1, 1, 0.3f, 0), glm::vec4(1.5f, 3, -0.5f, 1)}) {
      const Scene s = shadowScene(shading, light);
      const ShadowCount n = expectShadowFromGeometry(s, light, margin);
      EXPECT_GT(n.shadowed, 300) << int(shading);
      EXPECT_GT(n.lit, 5000) << int(shading);
      TraceStats stats;
      Renderer r;
      r.render(s, &stats);
      EXPECT_GT(stats.shadowRays, 10000u);
    }
  }
}

TEST(TraceShadows, ObjectsThatCastNoShadowsAndLightsWithoutRaysLeaveNone) {
  const glm::vec4 light(1, 1, 0.3f, 0);
  Scene s = shadowScene(Shading::Phong, light);
  Scene off = s;
  off.shadows.mode = ShadowMode::Off;
  const Image expected = render(off);
  Scene noCaster = s;
  noCaster.objects[1].castsShadows = false;
  EXPECT_EQ(render(noCaster), expected);
  Scene perLight = s;
  LightShadow lightOff;
  lightOff.mode = ShadowMode::Off;
  perLight.lightShadows = {lightOff};
  EXPECT_EQ(render(perLight), expected);
  // And the other way round: shadows off for the scene, on for the light.
  LightShadow lightOn;
  lightOn.mode = ShadowMode::Ray;
  off.lightShadows = {lightOn};
  EXPECT_NE(render(off), expected);
}

// `bias` means what the shadow maps make it mean (docs/shadow-maps.md): the receiver counts as
// lit this much closer to the light, along the ray to the light. Under a light 20° above the
// horizon, with bias 0.2, a plate 0.14 above the floor is 0.14/sin 20° = 0.41 away along the
// ray: it shadows the floor (the strip of its shadow beyond its edge, 0.14·cot 20° = 0.38 wide,
// is seen from above); a plate 0.05 above (0.15 along the ray) is within the bias and does not.
// (An offset of `bias` along the normal would start the rays above both plates.)
TEST(TraceShadows, TheBiasIsADistanceAlongTheRayToTheLight) {
  const float a = 20.0f * kPi / 180.0f;
  const glm::vec4 light(std::cos(a), std::sin(a), 0, 0);
  auto plateAt = [&](float height) {
    Scene s = shadowScene(Shading::Phong, light);
    s.shadows.bias = 0.2f;
    Object& plate = s.objects[1];
    plate.mesh = testing::grid(0.5f, 1);
    plate.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, height, 0)) *
                            glm::rotate(glm::mat4(1.0f), -kPi / 2, glm::vec3(1, 0, 0));
    return s;
  };
  auto pixelOf = [](float xWorld) { return int((xWorld + 2.0f) / 4.0f * 128.0f); };
  for (const float height : {0.14f, 0.05f}) {
    Scene s = plateAt(height);
    // The floor point halfway across the strip beyond the plate's edge (x = −0.5) that its
    // shadow covers, on the row through the plate's middle.
    const int x = pixelOf(-0.5f - 0.5f * height / std::tan(a)), y = 64;
    const Image traced = render(s);
    Scene lit = s;
    lit.objects[1].castsShadows = false;
    Scene dark = s;
    dark.lighting.lights[0].setEnabled(false);
    const glm::u8vec4 seen = traced.at(x, y);
    if (height > 0.1f) {
      EXPECT_TRUE(near(seen, render(dark).at(x, y))) << "plate at " << height << ": shadowed";
    } else {
      EXPECT_TRUE(near(seen, render(lit).at(x, y))) << "plate at " << height << ": lit";
    }
  }
}

TEST(TraceShadows, ALightWithARadiusHasAnUmbraAndAPenumbra) {
  const glm::vec4 light(1.5f, 3, -0.5f, 1);
  Scene s = shadowScene(Shading::Phong, light);
  LightShadow sphereLight;
  sphereLight.radius = 0.3f;
  sphereLight.samples = 64;
  s.lightShadows = {sphereLight};
  // Umbra: every path to the light's sphere passes through the ball. A point q is in it when the
  // ball covers the light's disc as seen from q: the angle between the two centres plus the
  // light's angular radius is below the ball's angular radius.
  const Image traced = render(s);
  Scene unlit = s;
  unlit.lighting.lights[0].setEnabled(false);
  Scene unshadowed = s;
  unshadowed.shadows.mode = ShadowMode::Off;
  const Image dark = render(unlit), bright = render(unshadowed);
  const glm::vec3 ball(0, 1, 0), centre(light);
  int umbra = 0, lit = 0, penumbra = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const glm::vec3 q = floorPoint(x, y);
      if (std::hypot(q.x, q.z) < 0.55f) continue;
      const float toBall =
          std::acos(glm::dot(glm::normalize(ball - q), glm::normalize(centre - q)));
      const float ballRadius = std::asin(0.5f / glm::length(ball - q));
      const float lightRadius = std::asin(0.3f / glm::length(centre - q));
      const float slack = 0.03f;  // the sphere's facets and a pixel
      if (toBall + lightRadius < ballRadius - slack) {
        ++umbra;
        EXPECT_TRUE(near(traced.at(x, y), dark.at(x, y))) << x << ", " << y;
      } else if (toBall - lightRadius > ballRadius + slack) {
        ++lit;
        EXPECT_TRUE(near(traced.at(x, y), bright.at(x, y))) << x << ", " << y;
      } else if (!near(traced.at(x, y), dark.at(x, y)) && !near(traced.at(x, y), bright.at(x, y))) {
        ++penumbra;
      }
    }
  }
  EXPECT_GT(umbra, 100);
  EXPECT_GT(lit, 5000);
  EXPECT_GT(penumbra, 200) << "partly visible light between the two";
}

// A black mirror floor (y = 0) reflecting a small red emissive ball at P = (0.4, 0.8, −0.5),
// seen in perspective from (0, 1.2, 3): the reflection's image is centred on the projection of
// P' = (0.4, −0.8, −0.5).
TEST(TraceReflection, AMirrorShowsAPointWhereItsMirrorImageProjects) {
  Scene s;
  s.width = s.height = 128;
  s.shading = Shading::Phong;
  s.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0, 1.2f, 3), glm::vec3(0, 0, -0.5f), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 50.0f;
  s.lighting.model.setAmbient(glm::vec4(0, 0, 0, 1));
  Object mirror;
  mirror.mesh = testing::grid(3.0f, 4);
  mirror.worldFromObject = glm::rotate(glm::mat4(1.0f), -kPi / 2, glm::vec3(1, 0, 0));
  mirror.front = Material{};
  mirror.front.setAmbient(glm::vec4(0, 0, 0, 1));
  mirror.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  mirror.optics.reflectance = glm::vec3(1.0f);
  s.objects.push_back(mirror);
  const glm::vec3 p(0.4f, 0.8f, -0.5f);
  Object ball;
  ball.mesh = testing::uvSphere(0.08f, 24, 12);
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), p);
  ball.front.setAmbient(glm::vec4(0, 0, 0, 1));
  ball.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  ball.front.setSpecular(glm::vec4(0, 0, 0, 1));
  ball.front.setEmission(glm::vec4(1, 0, 0, 1));
  s.objects.push_back(ball);
  auto pixelOf = [&](glm::vec3 world) {
    const glm::vec4 clip =
        s.camera.clipFromView(1.0f) * s.camera.viewFromWorld * glm::vec4(world, 1);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    // Window x, and the image row (top first) as a continuous coordinate.
    return glm::vec2((ndc.x + 1) * 64.0f, 128.0f - (ndc.y + 1) * 64.0f);
  };
  const glm::vec2 direct = pixelOf(p), mirrored = pixelOf(glm::vec3(p.x, -p.y, p.z));
  const Image image = render(s);
  // The red pixels nearer the mirror image than the ball, and their centroid.
  glm::vec2 sum(0.0f);
  int count = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      if (image.at(x, y).r < 128) continue;
      const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
      if (glm::length(c - mirrored) < glm::length(c - direct)) sum += c, ++count;
    }
  }
  ASSERT_GT(count, 10);
  const glm::vec2 centroid = sum / float(count);
  std::printf("mirror image at (%.2f, %.2f), predicted (%.2f, %.2f), %d pixels\n",
              double(centroid.x), double(centroid.y), double(mirrored.x), double(mirrored.y),
              count);
  EXPECT_NEAR(centroid.x, mirrored.x, 0.5f);
  EXPECT_NEAR(centroid.y, mirrored.y, 0.5f);
  // Without the mirror's reflectance, nothing red below the horizon.
  s.objects[0].optics.reflectance = glm::vec3(0.0f);
  EXPECT_LT(render(s).at(int(mirrored.x), int(mirrored.y)).r, 10);
}

// A 45° mirror turns the camera's rays (along −z, orthographic) to +x, toward a shiny sphere lit
// from −x (a directional light). Seen in the mirror, the sphere's viewer is back along the
// reflected rays, (−1, 0, 0): Blinn's half vector is then (−1, 0, 0) and the highlight sits at
// the sphere point facing the mirror, the centre of its image. Lit as the eye would see it
// directly (GL's infinite viewer, (0, 0, 1)), the half vector would be (−1, 0, 1)/√2 and the
// highlight 0.707 radii to the side (30 pixels left).
TEST(TraceReflection, AHighlightSeenInAMirrorIsTheOneTheMirrorSees) {
  Scene s;
  s.width = s.height = 128;
  s.shading = Shading::Phong;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.projection = Projection::Orthographic;
  s.camera.orthoHalfHeight = 1.5f;
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 20.0f;
  s.lighting.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(glm::vec4(-1, 0, 0, 0));
  s.lightPlacements = {LightPlacement{LightSpace::World}};
  s.trace.maxDepth = 1;
  Object mirror;
  mirror.mesh = testing::grid(4.0f, 1);
  mirror.worldFromObject = glm::rotate(glm::mat4(1.0f), kPi / 4, glm::vec3(0, 1, 0));
  mirror.front.setAmbient(glm::vec4(0, 0, 0, 1));
  mirror.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  mirror.optics.reflectance = glm::vec3(1.0f);
  s.objects.push_back(mirror);
  Object ball;
  ball.mesh = testing::uvSphere(1.0f, 96, 48);
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0));
  ball.front.setAmbient(glm::vec4(0, 0, 0, 1));
  ball.front.setDiffuse(glm::vec4(0.2f, 0, 0, 1));
  ball.front.setSpecular(glm::vec4(1, 1, 1, 1));
  ball.front.setShininess(64.0f);
  s.objects.push_back(ball);
  const Image image = render(s);
  // The highlight: the brightest green (the diffuse is red only).
  int best = -1;
  glm::ivec2 at{-1, -1};
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      if (image.at(x, y).g > best) best = image.at(x, y).g, at = {x, y};
    }
  }
  std::printf("mirror highlight at (%d, %d), green %d\n", at.x, at.y, best);
  EXPECT_GT(best, 200);
  EXPECT_NEAR(at.x, 64, 2);
  EXPECT_NEAR(at.y, 64, 2);
}

// A glass slab (thickness 1, ior 1.5) turned 40° about y in front of a small red emissive ball,
// seen orthographically along −z: the ball appears shifted sideways by
// d = t·sin(θ − θt)/cos θt, θt = asin(sin θ / n) (0.2795 units).
TEST(TraceRefraction, ASlabShiftsWhatIsBehindItAsSnellsLawSays) {
  const float theta = 40.0f * kPi / 180.0f, ior = 1.5f, thickness = 1.0f;
  const float thetaT = std::asin(std::sin(theta) / ior);
  const float shift = thickness * std::sin(theta - thetaT) / std::cos(thetaT);
  Scene s;
  s.width = s.height = 128;
  s.shading = Shading::Phong;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.projection = Projection::Orthographic;
  s.camera.orthoHalfHeight = 0.5f;
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 20.0f;
  s.lighting.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.trace.maxDepth = 4;
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), theta, glm::vec3(0, 1, 0));
  for (int side = 0; side < 2; ++side) {
    // The front face faces the camera (+z turned), the back face away from it: both outward.
    Object face;
    face.mesh = testing::grid(3.0f, 2);
    face.worldFromObject =
        turn * glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, side == 0 ? 0.5f : -0.5f)) *
        (side == 0 ? glm::mat4(1.0f) : glm::rotate(glm::mat4(1.0f), kPi, glm::vec3(0, 1, 0)));
    face.front.setAmbient(glm::vec4(0, 0, 0, 1));
    face.front.setDiffuse(glm::vec4(0, 0, 0, 1));
    face.front.setSpecular(glm::vec4(0, 0, 0, 1));
    face.optics.transmittance = glm::vec3(1.0f);
    face.optics.ior = ior;
    s.objects.push_back(face);
  }
  Object ball;
  ball.mesh = testing::uvSphere(0.05f, 24, 12);
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3));
  ball.front.setAmbient(glm::vec4(0, 0, 0, 1));
  ball.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  ball.front.setEmission(glm::vec4(1, 0, 0, 1));
  s.objects.push_back(ball);
  auto centroidX = [](const Image& image) {
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < 128; ++y) {
      for (int x = 0; x < 128; ++x) {
        if (image.at(x, y).r >= 128) sum += double(x) + 0.5, ++count;
      }
    }
    return count > 0 ? float(sum / count) : -1.0f;
  };
  const float seen = centroidX(render(s));
  const float predicted = 64.0f + shift * 128.0f;  // 128 pixels per unit
  std::printf("slab: ball at x = %.2f px, predicted %.2f (shift %.4f units)\n", double(seen),
              double(predicted), double(shift));
  EXPECT_NEAR(seen, predicted, 0.5f);
  // Without refraction (ior 1) the ball stays in the middle.
  for (int side = 0; side < 2; ++side) s.objects[std::size_t(side)].optics.ior = 1.0f;
  EXPECT_NEAR(centroidX(render(s)), 64.0f, 0.5f);
}

// The same objects with every triangle's winding reversed, drawn under glFrontFace(GL_CW): the
// same front faces, so the same picture (GL 2.1 §2.14.1).
Scene clockwiseTwin(const Scene& scene) {
  Scene s = scene;
  s.raster.frontFace = s.raster.frontFace == FrontFace::CounterClockwise
                           ? FrontFace::Clockwise
                           : FrontFace::CounterClockwise;
  for (Object& o : s.objects) {
    auto mesh = std::make_shared<Mesh>(*o.mesh);
    for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
      std::swap(mesh->indices[t + 1], mesh->indices[t + 2]);
    }
    o.mesh = mesh;
  }
  return s;
}

TEST(TraceRefraction, TheOutsideIsTheFrontFaceUnderEitherWinding) {
  // Light enters glass through its front faces: under glFrontFace(GL_CW) those are the
  // clockwise ones. The slab of the test above, wound the other way and drawn under GL_CW, must
  // bend the ray the same way (before: the counter-clockwise side was taken as the outside, so
  // every entry became an exit).
  Scene s;
  s.width = s.height = 64;
  s.shading = Shading::Phong;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.projection = Projection::Orthographic;
  s.camera.orthoHalfHeight = 0.5f;
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 20.0f;
  s.lighting.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.trace.maxDepth = 4;
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 40.0f * kPi / 180.0f, glm::vec3(0, 1, 0));
  for (int side = 0; side < 2; ++side) {
    Object face;
    face.mesh = testing::grid(3.0f, 2);
    face.worldFromObject =
        turn * glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, side == 0 ? 0.5f : -0.5f)) *
        (side == 0 ? glm::mat4(1.0f) : glm::rotate(glm::mat4(1.0f), kPi, glm::vec3(0, 1, 0)));
    face.front.setAmbient(glm::vec4(0, 0, 0, 1));
    face.front.setDiffuse(glm::vec4(0, 0, 0, 1));
    face.front.setSpecular(glm::vec4(0, 0, 0, 1));
    face.optics.transmittance = glm::vec3(1.0f);
    face.optics.ior = 1.5f;
    face.optics.fresnel = true;
    s.objects.push_back(face);
  }
  Object ball;
  ball.mesh = testing::uvSphere(0.1f, 24, 12);
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3));
  ball.front.setAmbient(glm::vec4(0, 0, 0, 1));
  ball.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  ball.front.setEmission(glm::vec4(1, 0, 0, 1));
  ball.back = ball.front;
  s.objects.push_back(ball);
  const Image ccw = render(s);
  const Image cw = render(clockwiseTwin(s));
  int red = 0, differ = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      red += ccw.at(x, y).r >= 128;
      differ += ccw.at(x, y) != cw.at(x, y);
    }
  }
  EXPECT_GT(red, 10) << "the ball is seen through the slab";
  EXPECT_EQ(differ, 0);
}

TEST(TraceRefraction, TotalInternalReflectionSendsEverythingBack) {
  // A ray leaving glass (ior 1.5) at 60° from the normal is past the critical angle (41.8°):
  // seen from inside a slab face, the red ball behind the face is not visible, its mirror
  // image in front is.
  Scene s;
  s.width = s.height = 64;
  s.shading = Shading::Phong;
  s.lighting.model.setAmbient(glm::vec4(0, 0, 0, 1));
  // The camera looks at the face (z = 0, outward normal +z, so it is seen from its back, from
  // inside the glass) along a direction 60° from its normal.
  const float a = 60.0f * kPi / 180.0f;
  const glm::vec3 eye(-2.0f * std::sin(a), 0, -2.0f * std::cos(a));
  s.camera.viewFromWorld = glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 10.0f;
  Object face;
  face.mesh = testing::grid(3.0f, 2);
  face.front.setAmbient(glm::vec4(0, 0, 0, 1));
  face.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  face.back = face.front;
  face.optics.transmittance = glm::vec3(1.0f);
  face.optics.ior = 1.5f;
  s.objects.push_back(face);
  auto red = [](glm::vec3 at) {
    Object o;
    o.mesh = testing::uvSphere(0.3f, 16, 8);
    o.worldFromObject = glm::translate(glm::mat4(1.0f), at);
    o.front.setAmbient(glm::vec4(0, 0, 0, 1));
    o.front.setDiffuse(glm::vec4(0, 0, 0, 1));
    o.front.setEmission(glm::vec4(1, 0, 0, 1));
    return o;
  };
  // Straight on through the face (where a ray would go with ior 1), and where the reflected ray
  // goes.
  s.objects.push_back(red(2.0f * glm::vec3(std::sin(a), 0, std::cos(a))));
  const Image through = render(s);
  EXPECT_LT(through.at(32, 32).r, 10) << "past the critical angle nothing gets out";
  s.objects[0].optics.ior = 1.0f;
  EXPECT_GT(render(s).at(32, 32).r, 200) << "with ior 1 the ball is seen through the face";
  s.objects[0].optics.ior = 1.5f;
  s.objects[1] = red(2.0f * glm::vec3(std::sin(a), 0, -std::cos(a)));
  EXPECT_GT(render(s).at(32, 32).r, 200) << "the reflected ray sees the ball in front";
}

TEST(TraceAntialiasing, StratifiedSamplesAverageAnEdgeAndTheProgressiveRendererGetsThere) {
  Scene s = testing::sphereScene(Shading::Phong, 48);
  s.clearColor = glm::vec4(0, 0, 0, 0);  // alpha 0 off the sphere: coverage shows in alpha
  const Image one = render(s);
  s.trace.samples = 4;
  const Image four = render(s);
  // Edge pixels get intermediate values; pixels well inside stay close to the one-sample ones.
  int partial = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 48; ++x) {
      const int a = four.at(x, y).a;
      partial += a > 0 && a < 255;
    }
  }
  EXPECT_GT(partial, 40) << "the silhouette's pixels are partly covered";
  EXPECT_NE(four, one);
  Renderer r;
  TraceStats stats;
  EXPECT_EQ(r.render(s, &stats), one) << "the first picture: one sample per pixel centre";
  EXPECT_EQ(stats.primaryRays, 48u * 48u);
  int passes = 0;
  while (r.refine(&stats)) ++passes;
  EXPECT_EQ(passes, 16);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.image(), four);
  EXPECT_FALSE(r.refine());
}

TEST(TraceAntialiasing, AdaptiveSubdivisionSpendsRaysOnEdgesOnly) {
  Scene s = testing::sphereScene(Shading::Phong, 48);
  s.trace.adaptive = true;
  s.trace.threshold = 0.1f;
  s.trace.adaptiveDepth = 3;
  TraceStats adaptive;
  const Image image = render(s, {}, &adaptive);
  s.trace.samples = 8;
  s.trace.adaptive = false;
  TraceStats grid;
  const Image dense = render(s, {}, &grid);
  // Fewer rays than 8×8 everywhere, more than one per pixel; within a few levels of it.
  EXPECT_LT(adaptive.primaryRays, grid.primaryRays / 4);
  EXPECT_GT(adaptive.primaryRays, 49u * 49u);
  int far = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 48; ++x) {
      const glm::ivec4 d = glm::abs(glm::ivec4(image.at(x, y)) - glm::ivec4(dense.at(x, y)));
      far += std::max({d.r, d.g, d.b, d.a}) > 24;
    }
  }
  EXPECT_LT(far, 20);
}

}  // namespace
}  // namespace lightlab::trace
