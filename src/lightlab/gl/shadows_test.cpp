// GL_SHADOWS_LIGHTLAB through the C API as a program uses it: a sphere above a floor, one
// glEnable added. Its shadow lies where geometry says under each light type, it equals the CPU
// renderer's shadowed picture of the same scene, and with the switch off (or no light casting)
// every pixel is today's.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/geometry/shapes.h"
#include "lightlab/gl/context.h"
#include "lightlab/gl/current.h"
#include "lightlab/gl/glext_lightlab.h"
#include "lightlab/image/diff.h"
#include "lightlab/render/render.h"

extern "C" void glutSolidSphere(double radius, GLint slices, GLint stacks);

namespace lightlab::gl {
namespace {

constexpr auto kNoError = static_cast<GLenum>(GL_NO_ERROR);
constexpr int kSize = 160;
constexpr float kHalf = 2.0f;                // the view: x, y in [−2, 2] (orthographic)
constexpr float kFloorZ = -2.0f;             // eye space: the floor z = −2 facing +z
const glm::vec3 kCentre(0.0f, 0.0f, -1.0f);  // the sphere, one unit above it
constexpr float kRadius = 0.5f;

// The floor as a mesh in eye space (n × n quads, +z up), so that GL and the renderer draw the
// same vertices.
Mesh floorMesh(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      m.positions.emplace_back(-kHalf + 2.0f * kHalf * float(i) / float(n),
                               -kHalf + 2.0f * kHalf * float(j) / float(n), kFloorZ);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto a = std::uint32_t(j * (n + 1) + i), b = a + 1, c = a + std::uint32_t(n + 1),
                 d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

void drawMesh(const Mesh& m) {
  glBegin(GL_TRIANGLES);
  for (const std::uint32_t i : m.indices) {
    glNormal3fv(&m.normals[i].x);
    glVertex3fv(&m.positions[i].x);
  }
  glEnd();
}

struct Light {
  const char* name;
  glm::vec4 position;  // eye space (the modelview is the identity when it is given)
  glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};
  float cutoff = 180.0f;
  int mapSize = 0;  // 0: the default
};

enum class Frame { Today, Shadowed, LightLess };

// The program: clear, an orthographic view from above, a light, the floor and a GLUT sphere,
// glFinish; `extra` runs after the setup (before the draws). Returns the picture bottom-up.
std::vector<unsigned char> drawScene(const Light& light, GLenum shadeModel, Frame frame,
                                     const std::function<void()>& extra = {}) {
  std::vector<unsigned char> pixels(std::size_t(kSize) * kSize * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  EXPECT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  if (frame == Frame::Shadowed) glEnable(GL_SHADOWS_LIGHTLAB);  // the one line
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-kHalf, kHalf, -kHalf, kHalf, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(shadeModel);
  glLightfv(GL_LIGHT0, GL_POSITION, &light.position.x);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &light.spotDirection.x);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, light.cutoff);
  if (light.mapSize != 0) glLighti(GL_LIGHT0, GL_SHADOW_MAP_SIZE_LIGHTLAB, light.mapSize);
  if (frame == Frame::LightLess) {
    const GLfloat black[] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  }
  if (extra) extra();
  static const Mesh floor = floorMesh(16);
  drawMesh(floor);
  glPushMatrix();
  glTranslatef(kCentre.x, kCentre.y, kCentre.z);
  glutSolidSphere(kRadius, 48, 24);
  glPopMatrix();
  glFinish();
  EXPECT_EQ(glGetError(), kNoError);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return pixels;
}

// How far (eye units) the ray from floor point q to the light passes outside the sphere
// (negative: through it).
float rayMargin(const glm::vec3& q, const Light& light) {
  glm::vec3 d;
  if (light.position.w == 0.0f) {
    d = glm::normalize(glm::vec3(light.position));
  } else {
    d = glm::normalize(glm::vec3(light.position) / light.position.w - q);
  }
  const float t = glm::dot(kCentre - q, d);
  const float distance = t < 0.0f ? glm::length(kCentre - q) : glm::length(kCentre - q - t * d);
  return distance - kRadius;
}

const Light kDirectional{"directional", {1.0f, 0.5f, 2.0f, 0.0f}};
const Light kSpot{
    "spot", {0.6f, 0.3f, 2.0f, 1.0f}, glm::normalize(glm::vec3(-0.6f, -0.3f, -4.0f)), 50.0f, 1024};
const Light kPoint{"point", {0.3f, 0.2f, 1.5f, 1.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 1024};

// Every floor pixel whose ray to the light passes through the sphere (by more than 0.04, about a
// pixel) shows the colour drawn without the light's diffuse and specular terms, every other one
// today's colour: Phong exactly, Gouraud and flat (lit at the vertices per light: shares) within
// one level. The three light types take the three kinds of map (orthographic, one perspective
// view, a cube).
TEST(GlShadows, SphereShadowOnTheFloorIsWhereGeometryPutsIt) {
  for (const Light& light : {kDirectional, kSpot, kPoint}) {
    for (GLenum model : {GLenum{GL_PHONG_LIGHTLAB}, GLenum{GL_SMOOTH}, GLenum{GL_FLAT}}) {
      const auto today = drawScene(light, model, Frame::Today);
      const auto shadowed = drawScene(light, model, Frame::Shadowed);
      const auto lightLess = drawScene(light, model, Frame::LightLess);
      const int tolerance = model == GL_PHONG_LIGHTLAB ? 0 : 1;
      int inside = 0, outside = 0, wrong = 0;
      for (int j = 0; j < kSize; ++j) {
        for (int i = 0; i < kSize; ++i) {
          const float x = -kHalf + (float(i) + 0.5f) * 2.0f * kHalf / kSize;
          const float y = -kHalf + (float(j) + 0.5f) * 2.0f * kHalf / kSize;
          if (x * x + y * y < (kRadius + 0.05f) * (kRadius + 0.05f)) continue;  // the sphere
          const float margin = rayMargin({x, y, kFloorZ}, light);
          if (std::abs(margin) < 0.04f) continue;  // the edge
          const std::size_t at = (std::size_t(j) * kSize + std::size_t(i)) * 4;
          const auto& expected = margin < 0.0f ? lightLess : today;
          (margin < 0.0f ? inside : outside) += 1;
          bool same = true;
          for (int c = 0; c < 3; ++c)
            same = same && std::abs(int(shadowed[at + c]) - int(expected[at + c])) <= tolerance;
          if (!same && wrong++ < 5) {
            ADD_FAILURE() << light.name << " model 0x" << std::hex << model << std::dec << " pixel "
                          << i << "," << j << (margin < 0.0f ? " (shadow)" : " (lit)") << ": "
                          << int(shadowed[at]) << " expected " << int(expected[at]);
          }
        }
      }
      EXPECT_EQ(wrong, 0) << light.name << " model 0x" << std::hex << model;
      EXPECT_GT(inside, 400) << light.name;
      EXPECT_GT(outside, 5000) << light.name;
    }
  }
}

// The numbers under the directional light, from the lighting equation: in the shadow only the
// ambient term (global 0.2 · material ambient 0.2 = 0.04), outside it plus the diffuse share
// 0.8 · n·L (n·L = 2/|(1, 0.5, 2)|); the shadow is the sphere's ellipse moved by −(x/z, y/z) of
// the light's direction times its height: centre (−0.5, −0.25).
TEST(GlShadows, ShadowIsDarkerByTheDiffuseShare) {
  const auto shadowed = drawScene(kDirectional, GL_SMOOTH, Frame::Shadowed);
  auto at = [&](float x, float y) {
    const int i = int((x + kHalf) / (2.0f * kHalf) * kSize);
    const int j = int((y + kHalf) / (2.0f * kHalf) * kSize);
    return int(shadowed[(std::size_t(j) * kSize + std::size_t(i)) * 4]);
  };
  const float nDotL = 2.0f / std::sqrt(1.0f + 0.25f + 4.0f);
  EXPECT_NEAR(at(-0.5f, -0.25f), 0.04f * 255.0f, 1.0f);
  EXPECT_NEAR(at(-0.5f - 0.3f, -0.25f), 0.04f * 255.0f, 1.0f);
  EXPECT_NEAR(at(1.5f, 1.5f), (0.04f + 0.8f * nDotL) * 255.0f, 1.0f);
  EXPECT_NEAR(at(-1.5f, 1.5f), (0.04f + 0.8f * nDotL) * 255.0f, 1.0f);
}

// Off, or on with nothing to shadow, it draws today's bits: never enabled, enabled and disabled
// before drawing, enabled with the light's own switch off, enabled with lighting off.
TEST(GlShadows, WithoutAShadowingLightEveryPixelIsToday) {
  for (GLenum model : {GLenum{GL_PHONG_LIGHTLAB}, GLenum{GL_SMOOTH}, GLenum{GL_FLAT}}) {
    const auto today = drawScene(kSpot, model, Frame::Today);
    EXPECT_EQ(drawScene(kSpot, model, Frame::Today,
                        [] {
                          glEnable(GL_SHADOWS_LIGHTLAB);
                          glDisable(GL_SHADOWS_LIGHTLAB);
                        }),
              today);
    EXPECT_EQ(drawScene(kSpot, model, Frame::Shadowed,
                        [] { glLighti(GL_LIGHT0, GL_SHADOWS_LIGHTLAB, GL_FALSE); }),
              today);
    const auto unlit = drawScene(kSpot, model, Frame::Today, [] { glDisable(GL_LIGHTING); });
    EXPECT_EQ(drawScene(kSpot, model, Frame::Shadowed, [] { glDisable(GL_LIGHTING); }), unlit);
    EXPECT_NE(drawScene(kSpot, model, Frame::Shadowed), today);
  }
}

// The CPU renderer (`lightlab render` with "shadows": {"mode": "map"}) draws the same scene's
// shadows: its camera at the origin looking down −z makes its world space GL's eye space, so both
// fit the same maps to the same boxes.
TEST(GlShadows, EqualsTheCpuRenderersShadowMaps) {
  Scene scene;
  scene.width = scene.height = kSize;
  scene.clearColor = glm::vec4(0, 0, 0, 1);
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHalfHeight = kHalf;
  scene.camera.nearPlane = -10.0f;
  scene.camera.farPlane = 10.0f;
  scene.lighting.lights[0].setEnabled(true);
  scene.lighting.lights[0].setPosition(kDirectional.position);
  scene.shadows.mode = ShadowMode::Map;
  Object floor, sphere;
  floor.mesh = std::make_shared<const Mesh>(floorMesh(16));
  const Mesh ball = uvSphere(kRadius, 48, 24);
  sphere.mesh = std::make_shared<const Mesh>(ball);
  sphere.worldFromObject = glm::translate(glm::mat4(1.0f), kCentre);
  scene.objects = {floor, sphere};
  auto drawWithGl = [&](GLenum model) {
    std::vector<unsigned char> pixels(std::size_t(kSize) * kSize * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    glEnable(GL_SHADOWS_LIGHTLAB);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-kHalf, kHalf, -kHalf, kHalf, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(model);
    glLightfv(GL_LIGHT0, GL_POSITION, &kDirectional.position.x);
    drawMesh(*floor.mesh);
    glTranslatef(kCentre.x, kCentre.y, kCentre.z);
    drawMesh(ball);
    glFinish();
    EXPECT_EQ(glGetError(), kNoError);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return Image::fromBottomUp(pixels.data(), kSize, kSize);
  };
  for (const auto& [model, shading] : {std::pair{GLenum{GL_PHONG_LIGHTLAB}, Shading::Phong},
                                       std::pair{GLenum{GL_SMOOTH}, Shading::Gouraud}}) {
    scene.shading = shading;
    const Image cpu = raster::render(scene);
    const ImageDiff d = compareImages(cpu, drawWithGl(model), 1);
    EXPECT_LE(d.pixelsOverTolerance, 0) << describe(d);
    EXPECT_GE(d.fractionExact, 0.999) << describe(d);
    // (Measured 2026-12-24: 0 of 25,600 pixels differ, Phong and Gouraud.) And the renderer did
    // draw a shadow:
    Scene unshadowed = scene;
    unshadowed.shadows.mode = ShadowMode::Off;
    EXPECT_GT(compareImages(cpu, raster::render(unshadowed), 8).pixelsOverTolerance, 500);
  }
}

// Each viewport is a scene of its own: a sphere drawn in the right half's viewport casts no
// shadow onto the floor of the left half's (the same eye-space coordinates), and lines and
// points, which neither cast nor receive, draw as today.
TEST(GlShadows, ViewportsShadowThemselvesOnly) {
  auto draw = [](bool shadows) {
    std::vector<unsigned char> pixels(std::size_t(2 * 64) * 64 * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 2 * 64, 64));
    if (shadows) glEnable(GL_SHADOWS_LIGHTLAB);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-kHalf, kHalf, -kHalf, kHalf, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_PHONG_LIGHTLAB);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, &kDirectional.position.x);
    static const Mesh floor = floorMesh(4);
    for (int half = 0; half < 2; ++half) {
      glViewport(64 * half, 0, 64, 64);
      glEnable(GL_LIGHTING);
      drawMesh(floor);
      if (half == 1) {
        glPushMatrix();
        glTranslatef(kCentre.x, kCentre.y, kCentre.z);
        glutSolidSphere(kRadius, 24, 12);
        glPopMatrix();
      }
      glDisable(GL_LIGHTING);
      glColor3f(1, 1, 0);
      glBegin(GL_LINES);
      glVertex3f(-1.9f, 1.5f, 0.0f);
      glVertex3f(1.9f, 1.6f, 0.0f);
      glEnd();
      glBegin(GL_POINTS);
      glVertex3f(1.5f, -1.5f, 0.0f);
      glEnd();
    }
    glFinish();
    EXPECT_EQ(glGetError(), kNoError);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return pixels;
  };
  const auto today = draw(false), shadowed = draw(true);
  auto half = [](const std::vector<unsigned char>& p, int h) {
    std::vector<unsigned char> out;
    for (int y = 0; y < 64; ++y) {
      const auto row = p.begin() + std::ptrdiff_t(y) * 2 * 64 * 4 + h * 64 * 4;
      out.insert(out.end(), row, row + 64 * 4);
    }
    return out;
  };
  EXPECT_EQ(half(shadowed, 0), half(today, 0));
  EXPECT_NE(half(shadowed, 1), half(today, 1));
}

// Frames drawn one after the other in one context (the maps' buffers reused) draw what a fresh
// context draws: the same frame twice, then with the light moved, then with another light type.
TEST(GlShadows, ConsecutiveFramesDrawWhatAFreshContextDraws) {
  std::vector<unsigned char> pixels(std::size_t(kSize) * kSize * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  Light moved = kDirectional;
  moved.position = {-1.0f, 0.3f, 2.0f, 0.0f};
  const Light sequence[] = {kDirectional, kDirectional, moved, kPoint, kSpot};
  for (const Light& light : sequence) {
    glEnable(GL_SHADOWS_LIGHTLAB);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-kHalf, kHalf, -kHalf, kHalf, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_PHONG_LIGHTLAB);
    glLightfv(GL_LIGHT0, GL_POSITION, &light.position.x);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &light.spotDirection.x);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, light.cutoff);
    glLighti(GL_LIGHT0, GL_SHADOW_MAP_SIZE_LIGHTLAB, light.mapSize != 0 ? light.mapSize : 2048);
    static const Mesh floor = floorMesh(16);
    drawMesh(floor);
    glPushMatrix();
    glTranslatef(kCentre.x, kCentre.y, kCentre.z);
    glutSolidSphere(kRadius, 48, 24);
    glPopMatrix();
    glFinish();
    EXPECT_EQ(glGetError(), kNoError);
    const std::vector<unsigned char> fresh = drawScene(light, GL_PHONG_LIGHTLAB, Frame::Shadowed);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    EXPECT_EQ(pixels, fresh) << light.name;
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

// The switch and the parameters as state: glIsEnabled/glGet, glGetLight, the ranges, display
// lists, and when the recorded primitives are drawn.
TEST(GlShadows, StateParametersAndTheFrameEnd) {
  std::vector<unsigned char> pixels(16 * 16 * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 16, 16));
  Context& c = *currentContext();
  EXPECT_FALSE(glIsEnabled(GL_SHADOWS_LIGHTLAB));
  GLfloat f = -1;
  GLint n = -1;
  glGetLightfv(GL_LIGHT3, GL_SHADOWS_LIGHTLAB, &f);
  EXPECT_EQ(f, 1.0f);
  glGetLightiv(GL_LIGHT3, GL_SHADOW_MAP_SIZE_LIGHTLAB, &n);
  EXPECT_EQ(n, 2048);
  glGetLightfv(GL_LIGHT3, GL_SHADOW_BIAS_LIGHTLAB, &f);
  EXPECT_FLOAT_EQ(f, 0.002f);
  glGetIntegerv(GL_SHADOW_PCF_SIZE_LIGHTLAB, &n);
  EXPECT_EQ(n, 3);
  glLighti(GL_LIGHT3, GL_SHADOW_MAP_SIZE_LIGHTLAB, 512);
  glLightf(GL_LIGHT3, GL_SHADOW_BIAS_LIGHTLAB, 0.01f);
  glLighti(GL_LIGHT3, GL_SHADOWS_LIGHTLAB, GL_FALSE);
  glLightModeli(GL_SHADOW_PCF_SIZE_LIGHTLAB, 5);
  EXPECT_EQ(glGetError(), kNoError);
  EXPECT_EQ(c.lightShadow(3), (LightShadowParams{false, 512, 0.01f}));
  glGetIntegerv(GL_SHADOW_PCF_SIZE_LIGHTLAB, &n);
  EXPECT_EQ(n, 5);
  // Out of range: GL_INVALID_VALUE, nothing changes.
  for (const auto& [pname, value] : {std::pair{GLenum{GL_SHADOW_MAP_SIZE_LIGHTLAB}, 8.0f},
                                     {GL_SHADOW_MAP_SIZE_LIGHTLAB, 9000.0f},
                                     {GL_SHADOW_MAP_SIZE_LIGHTLAB, 100.5f},
                                     {GL_SHADOW_BIAS_LIGHTLAB, -1.0f},
                                     {GL_SHADOW_BIAS_LIGHTLAB, 11.0f},
                                     {GL_SHADOW_BIAS_LIGHTLAB, NAN}}) {
    glLightf(GL_LIGHT3, pname, value);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE)) << std::hex << pname << value;
  }
  for (int size : {0, 16, -3}) {
    glLightModeli(GL_SHADOW_PCF_SIZE_LIGHTLAB, size);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE)) << size;
  }
  EXPECT_EQ(c.lightShadow(3), (LightShadowParams{false, 512, 0.01f}));
  glGetIntegerv(GL_SHADOW_PCF_SIZE_LIGHTLAB, &n);
  EXPECT_EQ(n, 5);
  glLightfv(GL_LIGHT0, GL_SHADOW_MAP_SIZE_LIGHTLAB, nullptr);  // ignored, as other NULL vectors
  EXPECT_EQ(glGetError(), kNoError);

  // A display list records the switch; glEnable between Begin and End is an error.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(GL_SHADOWS_LIGHTLAB);
  glEndList();
  EXPECT_FALSE(glIsEnabled(GL_SHADOWS_LIGHTLAB));
  glCallList(list);
  EXPECT_TRUE(glIsEnabled(GL_SHADOWS_LIGHTLAB));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_SHADOWS_LIGHTLAB, &b);
  EXPECT_EQ(b, GL_TRUE);
  glBegin(GL_TRIANGLES);
  glDisable(GL_SHADOWS_LIGHTLAB);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_TRUE(glIsEnabled(GL_SHADOWS_LIGHTLAB));

  // Recorded until the frame ends: glFinish, glClear, glReadPixels, glDisable.
  auto triangle = [] {
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
  };
  for (const auto& [name, end] : std::vector<std::pair<std::string, std::function<void()>>>{
           {"glFinish", [] { glFinish(); }},
           {"glFlush", [] { glFlush(); }},
           {"glClear", [] { glClear(GL_DEPTH_BUFFER_BIT); }},
           {"glReadPixels",
            [] {
              unsigned char p[4];
              glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
            }},
           {"glDisable", [] { glDisable(GL_SHADOWS_LIGHTLAB); }}}) {
    glEnable(GL_SHADOWS_LIGHTLAB);
    triangle();
    EXPECT_EQ(c.shadowRecordedPrimitives(), 1u) << name;
    end();
    EXPECT_EQ(c.shadowRecordedPrimitives(), 0u) << name;
  }
  glDisable(GL_SHADOWS_LIGHTLAB);
  triangle();
  EXPECT_EQ(c.shadowRecordedPrimitives(), 0u);
  EXPECT_EQ(glGetError(), kNoError);
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  ASSERT_NE(extensions, nullptr);
  EXPECT_NE(std::string(extensions).find("GL_LIGHTLAB_shadows"), std::string::npos);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace
}  // namespace lightlab::gl
