#include "bench_scenes.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/geometry/shapes.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::bench {
namespace {

constexpr glm::vec4 kClearColor{0.1f, 0.1f, 0.1f, 1.0f};  // opaque dark grey

// A fully saturated hue h ∈ [0, 1) mixed with white: 0 = white, 1 = the pure hue.
glm::vec3 hue(float h, float saturation) {
  const float r = std::fabs(h * 6.0f - 3.0f) - 1.0f;
  const float g = 2.0f - std::fabs(h * 6.0f - 2.0f);
  const float b = 2.0f - std::fabs(h * 6.0f - 4.0f);
  const glm::vec3 pure = glm::clamp(glm::vec3(r, g, b), 0.0f, 1.0f);
  return glm::mix(glm::vec3(1.0f), pure, saturation);
}

Scene frame(const SceneOptions& o, Shading shading) {
  Scene s;
  s.width = o.width > 0 ? o.width : (o.quick ? 320 : 1920);
  s.height = o.height > 0 ? o.height : (o.quick ? 180 : 1080);
  s.clearColor = kClearColor;
  s.shading = shading;
  s.raster.depthTest = true;
  s.raster.depthFunc = DepthFunc::Less;
  s.lighting.model.setAmbient(glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
  return s;
}

Material material(glm::vec3 diffuse, float shininess) {
  Material m;
  m.setAmbient(glm::vec4(diffuse * 0.3f, 1.0f));
  m.setDiffuse(glm::vec4(diffuse, 1.0f));
  m.setSpecular(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  m.setShininess(shininess);
  return m;
}

Scene sphereGrid(const SceneOptions& o, Shading shading) {
  Scene s = frame(o, shading);
  // 10 columns 3.2 apart and 10 rows 1.8 apart (16:9) of radius-0.9 spheres at z = 0, seen from
  // z = 22 with a 45° field of view: the grid spans the whole 1920×1080 frame.
  const float distance = 22.0f;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, distance), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 45.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 60.0f;
  s.raster.cull = CullMode::Back;  // closed spheres: as a real program draws them
  const int slices = o.quick ? 16 : 128, stacks = o.quick ? 8 : 64;
  const auto mesh = std::make_shared<const Mesh>(uvSphere(0.9f, slices, stacks));
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      Object obj;
      obj.mesh = mesh;
      obj.worldFromObject = glm::translate(
          glm::mat4(1.0f), glm::vec3((float(i) - 4.5f) * 3.2f, (float(j) - 4.5f) * 1.8f, 0.0f));
      obj.front = material(hue(float(i * 10 + j) / 100.0f, 0.5f) * 0.8f, 40.0f);
      obj.name = "sphere";
      s.objects.push_back(std::move(obj));
    }
  }
  s.lighting.lights = benchLights(8, -distance);
  return s;
}

Scene wallFloorSphere(const SceneOptions& o, std::size_t lights) {
  Scene s = frame(o, Shading::Phong);
  s.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0, 1.0f, 6.0f), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 45.0f;
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 50.0f;
  s.lighting.model.localViewer = true;
  // Back to front — wall, floor, sphere — so that every covered fragment passes the depth test.
  Object wall;
  wall.mesh = std::make_shared<const Mesh>(planeGrid(40.0f, 24.0f, 1, 1));
  wall.worldFromObject = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 3.0f, -4.0f)),
                                     std::numbers::pi_v<float> / 2, glm::vec3(1, 0, 0));
  wall.front = material(glm::vec3(0.3f, 0.3f, 0.33f), 20.0f);  // dim: 8 lights add up
  wall.name = "wall";
  Object floor;
  floor.mesh = std::make_shared<const Mesh>(planeGrid(40.0f, 10.0f, 1, 1));
  floor.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1.2f, 0.5f));
  floor.front = material(glm::vec3(0.6f, 0.55f, 0.5f), 10.0f);
  floor.name = "floor";
  Object sphere;
  sphere.mesh = std::make_shared<const Mesh>(uvSphere(1.6f, o.quick ? 32 : 128, o.quick ? 16 : 64));
  sphere.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.5f, 0));
  sphere.front = material(glm::vec3(0.8f, 0.5f, 0.3f), 60.0f);
  sphere.name = "sphere";
  s.objects = {wall, floor, sphere};
  s.lighting.lights = benchLights(lights, -6.0f);
  return s;
}

}  // namespace

std::vector<Light> benchLights(std::size_t count, float centreZ) {
  std::vector<Light> lights;
  const float scale = 8.0f / float(count);
  for (std::size_t i = 0; i < count; ++i) {
    Light l = Light::makeDefault(1);
    const float t = float(i) / float(count);
    const float a = 2.0f * std::numbers::pi_v<float> * t;
    const float c = std::cos(a), s = std::sin(a);
    const glm::vec3 colour = hue(t, 0.6f);
    l.setAmbient(glm::vec4(colour * 0.04f * scale, 1.0f));
    l.setDiffuse(glm::vec4(colour * 0.4f * scale, 1.0f));
    l.setSpecular(glm::vec4(colour * 0.5f * scale, 1.0f));
    switch (i % 3) {
      case 0:  // point, attenuated: 1/(0.5 + 0.02·d + 0.002·d²) ≈ 1.1 at d = 10
        l.setPosition(glm::vec4(10.0f * c, 6.0f * s, centreZ + 8.0f, 1.0f));
        l.setConstantAttenuation(0.5f);
        l.setLinearAttenuation(0.02f);
        l.setQuadraticAttenuation(0.002f);
        break;
      case 1: {  // spot from near the eye at a point of the scene
        const glm::vec3 p(4.0f * c, 3.0f * s, centreZ * 0.3f);
        const glm::vec3 target(8.0f * c, 4.5f * s, centreZ);
        l.setPosition(glm::vec4(p, 1.0f));
        l.setSpotDirection(target - p);
        l.setSpotCutoff(30.0f);
        l.setSpotExponent(8.0f);
        break;
      }
      default:  // directional
        l.setPosition(glm::vec4(c, s, 1.5f, 0.0f));
        break;
    }
    l.setEnabled(true);
    lights.push_back(l);
  }
  return lights;
}

Scene vertexScene(const SceneOptions& o) {
  return sphereGrid(o, Shading::Gouraud);
}

Scene fogScene(const SceneOptions& o) {
  Scene s = sphereGrid(o, Shading::Gouraud);
  // Depth cueing, as the Red Book's depthcue.c: linear fog over the spheres' depths (their
  // fronts 21.1 from the eye, their outlines 22) toward the clear colour.
  Fog fog;
  fog.mode = FogMode::Linear;
  fog.start = 20.8f;
  fog.end = 23.0f;
  fog.color = s.clearColor;
  s.fog = fog;
  return s;
}

Scene flatScene(const SceneOptions& o) {
  return sphereGrid(o, Shading::Flat);
}

Scene perPixelScene(const SceneOptions& o) {
  return wallFloorSphere(o, 8);
}

Scene lights32Scene(const SceneOptions& o) {
  return wallFloorSphere(o, 32);
}

Scene overdrawScene(const SceneOptions& o) {
  Scene s = frame(o, Shading::Gouraud);
  s.camera.viewFromWorld = glm::mat4(1.0f);  // at the origin, looking down −z
  s.camera.fovyDegrees = 45.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 20.0f;
  const float aspect = float(s.width) / float(s.height);
  const float tanHalf = std::tan(glm::radians(s.camera.fovyDegrees) / 2.0f);
  for (int k = 0; k < 8; ++k) {
    // Layer k at distance 10 − k, 10% larger than the frustum there: every layer covers the
    // whole screen, each nearer than the one before.
    const float d = 10.0f - float(k);
    const float h = 2.2f * d * tanHalf, w = h * aspect;
    Object q;
    q.mesh = std::make_shared<const Mesh>(planeGrid(w, h, 1, 1));
    q.worldFromObject = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -d)),
                                    std::numbers::pi_v<float> / 2, glm::vec3(1, 0, 0));
    q.front = material(hue(float(k) / 8.0f, 0.4f) * 0.8f, 20.0f);
    q.name = "layer";
    s.objects.push_back(std::move(q));
  }
  s.lighting.lights = benchLights(8, -6.0f);
  return s;
}

Scene blendedOverdrawScene(const SceneOptions& o) {
  Scene s = overdrawScene(o);
  // Translucent layers: alpha 0.5, blended over what is behind (GL_SRC_ALPHA,
  // GL_ONE_MINUS_SRC_ALPHA), still back to front under GL_LESS.
  for (Object& q : s.objects) {
    glm::vec4 d = q.front.diffuse();
    d.a = 0.5f;
    q.front.setDiffuse(d);
  }
  s.blend.enabled = true;
  s.blend.src = BlendFactor::SrcAlpha;
  s.blend.dst = BlendFactor::OneMinusSrcAlpha;
  return s;
}

Scene defaultBenchScene(const SceneOptions& o) {
  Scene s = defaultScene();
  if (o.width > 0 && o.height > 0) {
    s.width = o.width;
    s.height = o.height;
  } else if (o.quick) {
    s.width /= 2;
    s.height /= 2;
  }
  return s;
}

Scene shadowsBenchScene(const SceneOptions& o) {
  Scene s = defaultScene();
  s.width = o.width > 0 ? o.width : o.quick ? 480 : 1920;
  s.height = o.height > 0 ? o.height : o.quick ? 270 : 1080;
  s.shadows.mode = ShadowMode::Map;  // every light: a directional, a point (cube) and a spot
  return s;
}

Scene raytraceScene(const SceneOptions& o) {
  SceneOptions sized = o;
  if (sized.width <= 0 || sized.height <= 0) {
    sized.width = o.quick ? 320 : 1920;
    sized.height = o.quick ? 180 : 1080;
  }
  Scene s = defaultBenchScene(sized);
  s.shadows.mode = ShadowMode::Ray;
  s.trace.maxDepth = 2;
  s.trace.samples = 1;
  for (Object& obj : s.objects) {
    if (obj.name == "floor") obj.optics.reflectance = glm::vec3(0.25f);
  }
  return s;
}

Scene raytraceStudioScene(const SceneOptions& o) {
  SceneOptions sized = o;
  if (sized.width <= 0 || sized.height <= 0) {
    sized.width = o.quick ? 320 : 640;
    sized.height = o.quick ? 240 : 480;
  }
  Scene s = raytraceScene(sized);
  s.trace.maxDepth = 1;
  return s;
}

const std::vector<BenchScene>& benchScenes() {
  static const std::vector<BenchScene> scenes = {
      {"vertex", "10x10 grid of 128x64 UV spheres, 8 lights, Gouraud", vertexScene},
      {"perpixel", "big sphere before a wall and floor, 8 lights, Phong", perPixelScene},
      {"flat", "the vertex scene, flat shading", flatScene},
      {"lights32", "the perpixel scene with 32 lights, Phong", lights32Scene},
      {"overdraw", "8 full-screen quads back to front, 8 lights, Gouraud", overdrawScene},
      {"fog", "the vertex scene under linear fog (depth cueing)", fogScene},
      {"blended", "the overdraw scene's 8 layers translucent (alpha 0.5, SRC_ALPHA blending)",
       blendedOverdrawScene},
      {"default", "the built-in default scene", defaultBenchScene},
      {"shadows",
       "the default scene at 1920x1080 with shadow maps for its 3 lights (llvmpipe: without)",
       shadowsBenchScene},
  };
  return scenes;
}

std::size_t triangleCount(const Scene& s) {
  std::size_t n = 0;
  for (const Object& o : s.objects) n += o.mesh->indices.size() / 3;
  return n;
}

}  // namespace lightlab::bench
