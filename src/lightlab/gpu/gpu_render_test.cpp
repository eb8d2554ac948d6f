// GPU renderer against the CPU renderer: every shared differential scene (tests/scenes: the 29
// of mesa_raster_test and the 12 of mesa_phong_test) plus GPU-specific ones (the textbook
// variant, 12 lights, two-sided and colour-material combinations, separate specular over a
// texture, culling and facing, no lights) drawn by gpu::Renderer in a headless llvmpipe context
// and by raster::render; coverage and colours must agree (tolerances below). Also: draw() into
// a caller's framebuffer at an offset, state restoration, caches, and errors.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "differential_scenes.h"
#include "gpu_test_support.h"
#include "lightlab/fixed/names.h"
#include "lightlab/global/radiosity.h"
#include "lightlab/gpu/renderer.h"
#include "lightlab/render/render.h"
#include "lightlab/render/test_shapes.h"

namespace lightlab::gpu {
namespace {

using lightlab::testing::NamedScene;

std::shared_ptr<Texture> checker(TextureFilter f, TextureWrap w) {
  auto t = std::make_shared<Texture>(
      checkerTexture(16, 4, glm::u8vec4(230, 200, 60, 255), glm::u8vec4(40, 90, 200, 128)));
  t->filter = f;
  t->wrapS = t->wrapT = w;
  return t;
}

// Scenes beyond the shared ones: what only the GPU path generates differently (shader keys).
std::vector<NamedScene> gpuScenes() {
  using lightlab::testing::base;
  using lightlab::testing::openHemisphere;
  using lightlab::testing::sphere;
  std::vector<NamedScene> v;
  auto add = [&](std::string name, std::function<Scene()> f) {
    v.push_back({std::move(name), std::move(f)});
  };
  auto pointLight = [](Scene& s) {
    Light& l = s.lighting.lights[0];
    l.setPosition(glm::vec4(1.5f, 1.0f, 0.5f, 1));
    l.setConstantAttenuation(0.5f);  // 1/(k0 + …) > 1 near the light: textbook clamps it
    l.setLinearAttenuation(0.3f);
    l.setQuadraticAttenuation(0.1f);
  };
  for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    const std::string n(nameOf(kShadingNames, shading));
    add("textbook_" + n + "_point", [=] {
      Scene s = base(shading);
      s.variant = LightingVariant::Textbook;
      pointLight(s);
      s.objects.push_back(sphere(32, 16));
      return s;
    });
    add("textbook_" + n + "_local_viewer_spot", [=] {
      Scene s = base(shading);
      s.variant = LightingVariant::Textbook;
      s.lighting.model.localViewer = true;
      Light& l = s.lighting.lights[0];
      l.setPosition(glm::vec4(0.5f, 0.5f, 3.0f, 1));
      l.setSpotDirection(glm::vec3(-0.1f, -0.2f, -1));
      l.setSpotCutoff(25.0f);
      l.setSpotExponent(4.0f);
      s.objects.push_back(sphere(40, 20));
      return s;
    });
    add(n + "_twelve_lights", [=] {
      // More lights than GL_MAX_LIGHTS (8): the array size is compiled in.
      Scene s = base(shading);
      s.lighting = LightingState(12);
      for (int i = 0; i < 12; ++i) {
        Light& l = s.lighting.lights[std::size_t(i)];
        l.setEnabled(true);
        const float a = float(i) * 0.5236f;
        const glm::vec4 c(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.4f, 1);
        l.setPosition(i % 3 ? glm::vec4(std::cos(a), std::sin(a), 1, 0)
                            : glm::vec4(2 * std::cos(a), 2 * std::sin(a), 0.5f, 1));
        l.setDiffuse(c * 0.2f);
        l.setSpecular(c * 0.5f);
        l.setAmbient(glm::vec4(0.01f, 0.01f, 0.01f, 1));
      }
      s.objects.push_back(sphere(40, 20));
      return s;
    });
    add(n + "_two_sided_color_material_back", [=] {
      // Colour material on the back only (emission), per-vertex colours, two-sided.
      Scene s = base(shading);
      s.lighting.model.twoSide = true;
      Object o = openHemisphere();
      auto colored = std::make_shared<Mesh>(*o.mesh);
      for (const glm::vec3& p : colored->positions) {
        colored->colors.emplace_back(0.3f + 0.3f * p.x, 0.2f, 0.3f - 0.3f * p.z, 1);
      }
      o.mesh = colored;
      o.colorMaterial = {true, Face::Back, ColorMaterialMode::Emission};
      s.objects.push_back(o);
      return s;
    });
    add(n + "_color_material_specular_front", [=] {
      Scene s = base(shading);
      Object o = sphere(32, 16);
      o.color = glm::vec4(0.2f, 0.9f, 0.4f, 1);  // the current colour, no per-vertex colours
      o.colorMaterial = {true, Face::Front, ColorMaterialMode::Specular};
      s.objects.push_back(o);
      return s;
    });
    add(n + "_texture_separate_specular_decal", [=] {
      Scene s = base(shading);
      s.lighting.model.colorControl = ColorControl::SeparateSpecularColor;
      Object o = sphere(48, 24);
      o.front.setSpecular(glm::vec4(1));
      o.texture = checker(TextureFilter::Linear, TextureWrap::Repeat);
      o.texEnv = TexEnvMode::Decal;
      s.objects.push_back(o);
      return s;
    });
  }
  add("interpolated_two_sided_texture_replace", [] {
    Scene s = base(Shading::Interpolated);
    s.lighting.model.twoSide = true;
    Object o = openHemisphere();
    o.texture = checker(TextureFilter::Nearest, TextureWrap::ClampToEdge);
    o.texEnv = TexEnvMode::Replace;
    s.objects.push_back(o);
    return s;
  });
  add("phong_cull_back_clockwise", [] {
    // Clockwise front faces with back culling: the outside's counter-clockwise triangles are
    // back faces now and culled; the inside shows as front faces.
    Scene s = base(Shading::Phong);
    s.lighting.model.twoSide = true;
    s.raster.frontFace = FrontFace::Clockwise;
    s.raster.cull = CullMode::Back;
    s.objects.push_back(openHemisphere());
    return s;
  });
  add("gouraud_no_depth_test", [] {
    Scene s = base(Shading::Gouraud);
    s.raster.depthTest = false;
    s.objects.push_back(lightlab::testing::sphere(16, 8, glm::vec3(-0.4f, 0, 0), 0.9f));
    s.objects.push_back(lightlab::testing::sphere(16, 8, glm::vec3(0.5f, 0.1f, -0.3f), 0.9f));
    return s;
  });
  add("phong_no_lights", [] {
    // No light enabled: emission + global ambient only (no Lights block at all).
    Scene s = base(Shading::Phong);
    s.lighting.lights[0].setEnabled(false);
    Object o = lightlab::testing::sphere(32, 16);
    o.front.setEmission(glm::vec4(0.1f, 0.2f, 0.0f, 1));
    s.objects.push_back(o);
    return s;
  });
  add("gouraud_unnormalized_scaled", [] {
    // GL_NORMALIZE off under a scale: the normal's length (0.6⁻¹) scales n·L.
    Scene s = base(Shading::Gouraud);
    s.raster.normalize = false;
    Object o = lightlab::testing::sphere(32, 16);
    o.worldFromObject = glm::scale(glm::mat4(1.0f), glm::vec3(0.6f, 0.6f, 0.9f));
    s.objects.push_back(o);
    return s;
  });
  return v;
}

struct Case {
  NamedScene scene;
  std::string group;  // "raster", "phong", "gpu": the scene list it comes from
};

// What ctest and gtest print for a case (else gtest dumps the object's bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.group << "/" << c.scene.name;
}

std::vector<Case> allCases() {
  std::vector<Case> v;
  for (NamedScene& s : lightlab::testing::rasterScenes()) v.push_back({std::move(s), "raster"});
  for (NamedScene& s : lightlab::testing::phongScenes()) v.push_back({std::move(s), "phong"});
  for (NamedScene& s : gpuScenes()) v.push_back({std::move(s), "gpu"});
  return v;
}

// One renderer for the whole binary (programs, meshes and textures are cached in it).
Renderer& sharedRenderer() {
  static Renderer* renderer = new Renderer(GlslDialect::Gl330Core);
  return *renderer;
}

class GpuVsCpu : public ::testing::TestWithParam<Case> {};

TEST_P(GpuVsCpu, MatchesTheCpuRenderer) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  const Scene s = GetParam().scene.make();
  const Image gpu = sharedRenderer().render(s);
  const Image cpu = raster::render(s);
  // On llvmpipe (what CI runs), measured over all 64 scenes: coverage identical, max error 1,
  // at least 99.909% of pixels exact. Coverage: the same rasterizer as under OSMesa, which
  // render.cpp reproduces, so 0. Colour: both evaluate the same float equation in the same
  // order; llvmpipe's GLSL has its own pow (exp2/log2 polynomials), rsqrt and rcp, so a value
  // near a rounding boundary lands one level off. 1/255 for per-vertex lighting, as
  // mesa_raster_test; 2/255 for per-pixel Phong, as mesa_phong_test (steep highlights
  // amplify pow's error). At least 99.9% exact.
  // Another driver rasterizes with its own precision and rules: coverage may then differ on
  // 1% of the pixels, colours by 3/255 on 90%.
  const bool llvmpipe =
      std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))).find("llvmpipe") !=
      std::string::npos;
  const bool phong = s.shading == Shading::Phong;
  long coverageTolerance = 0;
  int maxError = phong ? 2 : 1;
  double minExact = 0.999;
  if (!llvmpipe) {
    coverageTolerance = long(s.width) * s.height / 100;
    maxError = 3;
    minExact = 0.9;
  }
  testing::expectImagesMatch(GetParam().group + "/" + GetParam().scene.name, gpu, cpu,
                             coverageTolerance, maxError, minExact);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GpuVsCpu, ::testing::ValuesIn(allCases()),
                         [](const auto& p) { return p.param.group + "_" + p.param.scene.name; });

// Radiosity's solution is view-independent vertex colours (GL_EMISSION through colour
// material, Gouraud): the GPU renderer walks through it as the CPU rasterizer draws it. A closed
// box of six walls, each its own reflectance, the ceiling emitting, seen from inside.
TEST(GpuRenderer, DrawsARadiositySolutionAsTheCpuRendererDoes) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  Scene s;
  s.width = 96;
  s.height = 96;
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  const glm::vec3 o(0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const struct Wall {
    glm::vec3 a, b, c, d, rho;
    float emission;
  } walls[] = {
      {o, z, x + z, x, {0.7f, 0.7f, 0.7f}, 0.0f},              // floor
      {y, y + x, y + x + z, y + z, {0.7f, 0.7f, 0.7f}, 0.9f},  // ceiling, emitting
      {o, y, z + y, z, {0.7f, 0.1f, 0.1f}, 0.0f},              // x = 0: red
      {x, x + z, x + y + z, x + y, {0.1f, 0.6f, 0.1f}, 0.0f},  // x = 1: green
      {o, x, y + x, y, {0.7f, 0.7f, 0.7f}, 0.0f},              // back
      {z, z + y, z + x + y, z + x, {0.7f, 0.7f, 0.7f}, 0.0f},  // front
  };
  for (const Wall& w : walls) {
    auto m = std::make_shared<Mesh>();
    const glm::vec3 n = glm::normalize(glm::cross(w.b - w.a, w.c - w.a));
    for (const glm::vec3& p : {w.a, w.b, w.c, w.d}) {
      m->positions.push_back(p);
      m->normals.push_back(n);
    }
    m->indices = {0, 1, 2, 0, 2, 3};
    Object obj;
    obj.mesh = m;
    obj.front.setDiffuse(glm::vec4(w.rho, 1.0f));
    obj.front.setEmission(glm::vec4(glm::vec3(w.emission), 1.0f));
    obj.back = obj.front;
    s.objects.push_back(obj);
  }
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0.5f, 0.5f, 0.95f), glm::vec3(0.5f, 0.45f, 0.0f),
                                       glm::vec3(0.0f, 1.0f, 0.0f));
  s.camera.fovyDegrees = 70.0f;
  RadiositySettings settings;
  settings.elementSize = 0.1f;
  settings.tolerance = 1e-3f;
  const Scene display =
      global::radiosityDisplayScene(s, global::solveRadiosity(s, settings), settings);
  const Image gpu = sharedRenderer().render(display);
  const Image cpu = raster::render(display);
  // Colour bleeding is there to agree on: the floor by the red wall redder than by the green.
  const glm::u8vec4 left = cpu.at(8, 90), right = cpu.at(88, 90);
  EXPECT_GT(int(left.r) - int(left.g), int(right.r) - int(right.g) + 10);
  testing::expectImagesMatch("radiosity_box", gpu, cpu, 0, 1, 0.999);
}

TEST(GpuRenderer, DrawsIntoTheCallersFramebufferAtAnOffsetAndRestoresState) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  Renderer& renderer = sharedRenderer();
  const Scene s = lightlab::testing::phongScenes()[0].make();
  const Image alone = renderer.render(s);

  // A caller's 200×160 framebuffer, cleared to grey, with its own state set.
  GLuint fbo = 0, rb[2] = {0, 0};
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 200, 160);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 200, 160);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, 200, 160);
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glScissor(1, 2, 3, 4);
  glDepthFunc(GL_ALWAYS);
  glFrontFace(GL_CW);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);

  renderer.draw(s, 40, 20);

  GLint viewport[4], scissor[4], depthFunc = 0, frontFace = 0, program = -1;
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetIntegerv(GL_SCISSOR_BOX, scissor);
  glGetIntegerv(GL_DEPTH_FUNC, &depthFunc);
  glGetIntegerv(GL_FRONT_FACE, &frontFace);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  EXPECT_EQ(viewport[2], 200);
  EXPECT_EQ(viewport[3], 160);
  EXPECT_EQ(scissor[0], 1);
  EXPECT_EQ(scissor[3], 4);
  EXPECT_EQ(depthFunc, GL_ALWAYS);
  EXPECT_EQ(frontFace, GL_CW);
  EXPECT_EQ(program, 0);
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
  GLint polygonMode[2] = {0, 0};
  glGetIntegerv(GL_POLYGON_MODE, polygonMode);
  EXPECT_EQ(polygonMode[0], GL_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  std::vector<unsigned char> pixels(200 * 160 * 4);
  glReadPixels(0, 0, 200, 160, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  const Image all = Image::fromBottomUp(pixels.data(), 200, 160);
  // Inside the scene's rectangle the same pixels as render(); outside, the caller's grey.
  long differ = 0, touchedOutside = 0;
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 200; ++x) {
      const int sx = x - 40, sy = y - (160 - 20 - s.height);  // rows counted from the top
      if (sx >= 0 && sx < s.width && sy >= 0 && sy < s.height) {
        differ += all.at(x, y) != alone.at(sx, sy);
      } else {
        touchedOutside += all.at(x, y) != glm::u8vec4(128, 128, 128, 255);
      }
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(touchedOutside, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(2, rb);
  glDisable(GL_BLEND);
  glFrontFace(GL_CCW);
  glDepthFunc(GL_LESS);
}

TEST(GpuRenderer, CachesProgramsPerKeyAndMeshesPerPointer) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  Renderer renderer;
  Scene s = lightlab::testing::base(Shading::Gouraud);
  s.objects.push_back(lightlab::testing::sphere(12, 6, glm::vec3(-0.5f, 0, 0), 0.5f));
  s.objects.push_back(lightlab::testing::sphere(12, 6, glm::vec3(0.5f, 0, 0), 0.5f));
  s.objects[1].mesh = s.objects[0].mesh;  // one mesh, two objects
  const Image first = renderer.render(s);
  EXPECT_EQ(renderer.programCount(), 1u);
  EXPECT_EQ(renderer.meshCount(), 1u);
  EXPECT_EQ(renderer.render(s), first);
  EXPECT_EQ(renderer.programCount(), 1u);
  // A new mesh pointer is uploaded anew (and the old one dropped once it no longer exists).
  s.objects[0].mesh = std::make_shared<Mesh>(*s.objects[0].mesh);
  s.objects[1].mesh = s.objects[0].mesh;
  EXPECT_EQ(renderer.render(s), first);
  EXPECT_EQ(renderer.meshCount(), 1u);
  // Interpolated shading expands the same mesh (face normals per corner): a second upload.
  s.shading = Shading::Interpolated;
  renderer.render(s);
  EXPECT_EQ(renderer.meshCount(), 2u);
  EXPECT_EQ(renderer.programCount(), 2u);
}

TEST(GpuRenderer, RejectsBadScenesAndSizesWithClearErrors) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  Renderer renderer;
  Scene s = lightlab::testing::base(Shading::Gouraud);
  s.width = 16385;
  EXPECT_THROW(
      {
        try {
          renderer.render(s);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("16384"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  s.width = 16;
  Object o = lightlab::testing::sphere(8, 4);
  auto bad = std::make_shared<Mesh>(*o.mesh);
  bad->indices.push_back(99999);
  bad->indices.push_back(0);
  bad->indices.push_back(1);
  o.mesh = bad;
  s.objects.push_back(o);
  EXPECT_THROW(renderer.render(s), std::invalid_argument);
}

TEST(GpuRenderer, RendersTheLargestSize) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  GLint maxRenderbuffer = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
  if (maxRenderbuffer < Image::kMaxSize)
    GTEST_SKIP() << "GL_MAX_RENDERBUFFER_SIZE " << maxRenderbuffer;
  Renderer renderer;
  Scene s = lightlab::testing::base(Shading::Gouraud);
  s.width = Image::kMaxSize;  // a 16384 × 2 strip through the middle of the sphere
  s.height = 2;
  s.objects.push_back(lightlab::testing::sphere(12, 6));
  const Image image = renderer.render(s);
  EXPECT_EQ(image.width(), Image::kMaxSize);
  EXPECT_EQ(image.height(), 2);
  EXPECT_EQ(image, raster::render(s));
}

TEST(GpuRenderer, ShaderErrorsCarryTheLogAndTheOffendingLine) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  ShaderSource bad = generateShaders(ShaderKey{}, GlslDialect::Gl330Core);
  bad.fragment += "void broken() { undefinedThing = 1.0; }\n";
  try {
    compileProgram(bad, "[broken]");
    ADD_FAILURE() << "compiled";
  } catch (const ShaderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fragment shader of [broken]"), std::string::npos) << what;
    EXPECT_NE(what.find("undefinedThing = 1.0"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace lightlab::gpu
