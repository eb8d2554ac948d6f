#include "lightlab/scene/scene_json.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/image/png.h"
#include "lightlab/scene/lighting_json.h"
#include "lightlab/scene/materials.h"

namespace lightlab {
namespace {

const std::filesystem::path kExamples = LIGHTLAB_EXAMPLES_DIR;
const std::filesystem::path kDocs = LIGHTLAB_DOCS_DIR;

Scene load(std::string_view text, const std::vector<std::string>& overrides = {}) {
  return loadScene(text, "scene.json", overrides);
}

// The message of the InputError that loading `text` throws.
std::string errorOf(std::string_view text, const std::vector<std::string>& overrides = {}) {
  try {
    load(text, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void expectNear(const glm::vec4& a, const glm::vec4& b, float eps = 1e-5f) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}
void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}

// A scene file with its sources (what saving needs), and saving one.
SceneFile loadFile(std::string_view text, const std::vector<std::string>& overrides = {},
                   const std::filesystem::path& baseDir = {}) {
  return loadSceneWithSources(text, "scene.json", overrides, baseDir);
}
nlohmann::json save(const SceneFile& f) {
  return saveScene(f.scene, f.sources);
}

void expectSameScene(const SceneFile& fa, const SceneFile& fb) {
  EXPECT_EQ(save(fa), save(fb));
  const Scene& a = fa.scene;
  const Scene& b = fb.scene;
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.camera.viewFromWorld, b.camera.viewFromWorld);
  EXPECT_EQ(a.lighting, b.lighting);
  EXPECT_EQ(a.shading, b.shading);
  EXPECT_EQ(a.shadows, b.shadows);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.radiosity, b.radiosity);
  EXPECT_EQ(a.toneMap, b.toneMap);
  EXPECT_EQ(a.photon, b.photon);
  EXPECT_EQ(a.pathtrace, b.pathtrace);
  for (std::size_t i = 0; i < a.lighting.lights.size(); ++i) {
    EXPECT_EQ(lightShadow(a.lightShadows, i), lightShadow(b.lightShadows, i)) << "light " << i;
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const Object& x = a.objects[i];
    const Object& y = b.objects[i];
    EXPECT_EQ(x.worldFromObject, y.worldFromObject);
    EXPECT_EQ(x.front, y.front);
    EXPECT_EQ(x.back, y.back);
    EXPECT_EQ(x.colorMaterial, y.colorMaterial);
    EXPECT_EQ(x.color, y.color);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.optics, y.optics);
    EXPECT_EQ(x.castsShadows, y.castsShadows);
    ASSERT_TRUE(x.mesh && y.mesh);
    EXPECT_EQ(x.mesh->positions, y.mesh->positions);
    EXPECT_EQ(x.mesh->indices, y.mesh->indices);
    EXPECT_EQ(bool(x.texture), bool(y.texture));
    if (x.texture && y.texture) {
      EXPECT_EQ(x.texture->texels, y.texture->texels);
    }
  }
}

constexpr std::string_view kSphere = R"({"objects": [{"shape": "uvSphere"}]})";

TEST(SceneJson, EmptyDocumentHasDefaults) {
  const Scene s = load("{}");
  EXPECT_EQ(s.width, 512);
  EXPECT_EQ(s.height, 384);
  EXPECT_EQ(s.clearColor, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(s.camera.viewFromWorld, glm::mat4(1.0f));
  EXPECT_EQ(s.camera.projection, Projection::Perspective);
  EXPECT_EQ(s.camera.fovyDegrees, 45.0f);
  EXPECT_FALSE(s.camera.lookAt);
  EXPECT_EQ(s.variant, LightingVariant::OpenGL);
  EXPECT_EQ(s.shading, Shading::Gouraud);
  EXPECT_EQ(s.lighting, LightingState());
  EXPECT_EQ(s.raster.cull, CullMode::None);
  EXPECT_TRUE(s.raster.depthTest);
  EXPECT_TRUE(s.objects.empty());
}

TEST(SceneJson, TopLevelKeys) {
  const Scene s = load(R"({"width": 64, "height": 32, "clear_color": [0.5, 0.25, 0],
    "variant": "textbook", "shading": "phong",
    "light_model": {"ambient": [0.1, 0.1, 0.1], "two_side": true,
                    "color_control": "separate_specular_color", "local_viewer": true}})");
  EXPECT_EQ(s.width, 64);
  EXPECT_EQ(s.height, 32);
  EXPECT_EQ(s.clearColor, glm::vec4(0.5f, 0.25f, 0.0f, 1.0f));
  EXPECT_EQ(s.variant, LightingVariant::Textbook);
  EXPECT_EQ(s.shading, Shading::Phong);
  EXPECT_EQ(s.lighting.model.ambient(), glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
  EXPECT_TRUE(s.lighting.model.twoSide);
  EXPECT_TRUE(s.lighting.model.localViewer);
  EXPECT_EQ(s.lighting.model.colorControl, ColorControl::SeparateSpecularColor);
  for (const EnumName<Shading>& e : kShadingNames) {
    EXPECT_EQ(load(fmt::format(R"({{"shading": "{}"}})", e.name)).shading, e.value);
  }
}

TEST(SceneJson, Camera) {
  const Scene s = load(R"({"camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0],
    "fovy_degrees": 30, "near": 1, "far": 10}})");
  EXPECT_EQ(s.camera.viewFromWorld,
            glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
  ASSERT_TRUE(s.camera.lookAt);
  EXPECT_EQ(s.camera.lookAt->eye, glm::vec3(0, 0, 5));
  EXPECT_EQ(s.camera.fovyDegrees, 30.0f);
  EXPECT_EQ(s.camera.nearPlane, 1.0f);
  EXPECT_EQ(s.camera.farPlane, 10.0f);

  const Scene o = load(R"({"camera": {"projection": "orthographic", "ortho_half_height": 3,
    "near": -5, "far": 5, "view_matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 1,2,3,1]}})");
  EXPECT_EQ(o.camera.projection, Projection::Orthographic);
  EXPECT_EQ(o.camera.orthoHalfHeight, 3.0f);
  EXPECT_EQ(o.camera.nearPlane, -5.0f);
  EXPECT_EQ(o.camera.viewFromWorld[3], glm::vec4(1, 2, 3, 1));
  EXPECT_FALSE(o.camera.lookAt);
}

// An eye at 1e30 said "eye, center and up give no view": glm::lookAt's float arithmetic
// overflows there, though the view is valid.
TEST(SceneJson, CameraFarAwayStillGivesItsView) {
  const Scene s = loadScene(
      R"({"camera": {"eye": [0, 0, 1e30], "center": [0, 0, 0], "up": [0, 1, 0]}})", "scene.json");
  const glm::mat4& v = s.camera.viewFromWorld;
  EXPECT_EQ(v * glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, -1e30f, 1)) << "the origin, ahead";
  EXPECT_EQ(v * glm::vec4(0, 1, 0, 0), glm::vec4(0, 1, 0, 0)) << "up stays up";
  // Tiny distances underflow in float likewise.
  const Scene t =
      loadScene(R"({"camera": {"eye": [1e-25, 0, 0], "center": [0, 0, 0], "up": [0, 0, 1e-25]}})",
                "scene.json");
  EXPECT_EQ(t.camera.viewFromWorld * glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 1, 0));
  // Parallel is still parallel at any magnitude; and a view beyond floats is said to be.
  EXPECT_EQ(
      errorOf(R"({"camera": {"eye": [1e30, 1e30, 1e30], "center": [0, 0, 0], "up": [1, 1, 1]}})"),
      "scene.json:1:12: camera: eye, center and up give no view (expected center != eye "
      "and up not parallel to center - eye)");
  EXPECT_EQ(
      errorOf(R"({"camera": {"eye": [3e38, 3e38, 3e38], "center": [0, 0, 0], "up": [0, 1, 0]}})"),
      "scene.json:1:12: camera: eye, center and up give a view matrix beyond the float "
      "range (expected an eye nearer the origin, |eye| < 1e38)");
}

TEST(SceneJson, Raster) {
  const Scene s = load(R"({"raster": {"cull": "back", "front_face": "cw", "depth_test": false,
    "depth_func": "lequal", "clear_depth": 0.5, "depth_range": [0.25, 0.75], "normalize": false,
    "rescale_normal": true}})");
  EXPECT_EQ(s.raster.cull, CullMode::Back);
  EXPECT_EQ(s.raster.frontFace, FrontFace::Clockwise);
  EXPECT_FALSE(s.raster.depthTest);
  EXPECT_EQ(s.raster.depthFunc, DepthFunc::LessEqual);
  EXPECT_EQ(s.raster.clearDepth, 0.5f);
  EXPECT_EQ(s.raster.depthNear, 0.25f);
  EXPECT_EQ(s.raster.depthFar, 0.75f);
  EXPECT_FALSE(s.raster.normalize);
  EXPECT_TRUE(s.raster.rescaleNormal);
  for (const EnumName<DepthFunc>& e : kDepthFuncNames) {
    EXPECT_EQ(load(fmt::format(R"({{"raster": {{"depth_func": "{}"}}}})", e.name)).raster.depthFunc,
              e.value);
  }
}

TEST(SceneJson, ObjectShapeTransformAndMaterials) {
  const SceneFile f =
      loadFile(R"({"materials": {"shiny": {"specular": [1, 1, 1, 1], "shininess": 100}},
    "objects": [
      {"name": "ball", "shape": "uvSphere", "params": {"radius": 2, "slices": 8, "stacks": 4},
       "transform": {"translate": [1, 2, 3], "rotate": {"angle_degrees": 90, "axis": [0, 0, 1]},
                     "scale": [2, 2, 2]},
       "material": "Polished_Gold", "back_material": "shiny",
       "color_material": {"mode": "diffuse"}, "color": [1, 0, 0]},
      {"shape": "cube", "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,0,0,1],
       "material": {"diffuse": [0, 0, 1, 1]}, "front_material": {"shininess": 7}}]})");
  const Scene& s = f.scene;
  ASSERT_EQ(s.objects.size(), 2u);
  ASSERT_EQ(f.sources.objects.size(), 2u);
  const Object& a = s.objects[0];
  EXPECT_EQ(a.name, "ball");
  EXPECT_EQ(f.sources.objects[0].shape, "uvSphere");
  EXPECT_EQ(f.sources.objects[0].params.radius, 2.0f);
  EXPECT_EQ(f.sources.objects[0].params.slices, 8);
  ASSERT_TRUE(a.mesh);
  EXPECT_FALSE(a.mesh->positions.empty());
  const glm::mat4 trs = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                        glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  EXPECT_EQ(a.worldFromObject, trs);
  EXPECT_EQ(a.front, findMaterialPreset("polished gold")->material);
  EXPECT_EQ(a.back.specular(), glm::vec4(1.0f));
  EXPECT_EQ(a.back.shininess(), 100.0f);
  EXPECT_EQ(a.back.diffuse(), Material().diffuse());
  EXPECT_TRUE(a.colorMaterial.enabled);
  EXPECT_EQ(a.colorMaterial.mode, ColorMaterialMode::Diffuse);
  EXPECT_EQ(a.color, glm::vec4(1, 0, 0, 1));
  EXPECT_FALSE(a.texture);

  const Object& b = s.objects[1];
  EXPECT_EQ(b.worldFromObject[3], glm::vec4(5, 0, 0, 1));
  EXPECT_EQ(b.front.diffuse(), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(b.front.shininess(), 7.0f);
  EXPECT_EQ(b.back.diffuse(), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(b.back.shininess(), 0.0f);
}

TEST(SceneJson, NamedMaterialShadowsPreset) {
  const Scene s = load(R"({"materials": {"gold": {"diffuse": [0, 1, 0, 1]}},
    "objects": [{"shape": "cube", "material": "gold"}]})");
  EXPECT_EQ(s.objects[0].front.diffuse(), glm::vec4(0, 1, 0, 1));
}

TEST(SceneJson, CheckerTexture) {
  const Scene s = load(R"({"objects": [{"shape": "cube", "texture": {"checker": {"size": 4,
    "squares": 2, "colors": [[1, 0, 0, 1], [0, 0, 1, 1]]}, "filter": "nearest",
    "wrap_s": "clamp_to_edge", "env": "replace"}}]})");
  const Object& o = s.objects[0];
  ASSERT_TRUE(o.texture);
  EXPECT_EQ(o.texture->width, 4);
  EXPECT_EQ(o.texture->height, 4);
  EXPECT_EQ(o.texture->filter, TextureFilter::Nearest);
  EXPECT_EQ(o.texture->wrapS, TextureWrap::ClampToEdge);
  EXPECT_EQ(o.texture->wrapT, TextureWrap::Repeat);
  EXPECT_EQ(o.texEnv, TexEnvMode::Replace);
  EXPECT_EQ(o.texture->texels[0], glm::u8vec4(255, 0, 0, 255));   // (0, 0)
  EXPECT_EQ(o.texture->texels[2], glm::u8vec4(0, 0, 255, 255));   // (2, 0)
  EXPECT_EQ(o.texture->texels[10], glm::u8vec4(255, 0, 0, 255));  // (2, 2)
}

TEST(SceneJson, PngTextureIsFlippedToBottomUp) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scene_json_test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Image image(1, 2);
  image.at(0, 0) = {255, 0, 0, 255};  // top
  image.at(0, 1) = {0, 255, 0, 255};  // bottom
  writePng(image, dir / "tex.png");
  const SceneFile f =
      loadFile(R"({"objects": [{"shape": "cube", "texture": {"file": "tex.png"}}]})", {}, dir);
  const Scene& s = f.scene;
  const Texture& t = *s.objects[0].texture;
  EXPECT_EQ(t.texels[0], glm::u8vec4(0, 255, 0, 255));  // row 0 is t = 0, the bottom
  EXPECT_EQ(t.texels[1], glm::u8vec4(255, 0, 0, 255));
  EXPECT_EQ(f.sources.objects[0].texture.file, "tex.png");
}

// Light placement: world space uses the camera's view, eye space none, object space the view
// times the object's transform (glLightfv with that modelview).
TEST(SceneJson, LightPlacement) {
  const Scene s = load(R"({"camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
    "objects": [{"name": "lamp", "shape": "cube",
                 "transform": {"translate": [1, 0, 0], "rotate": {"angle_degrees": 90,
                                                                  "axis": [0, 1, 0]}}}],
    "lights": [
      {"position": [0, 0, 0, 1], "spot_direction": [0, -1, 0]},
      {"space": "eye", "position": [0, 0, 0, 1]},
      {"space": "object", "object": "lamp", "position": [0, 0, 1, 1], "spot_direction": [0, 0, 1]},
      {"space": "object", "object": 0, "position": [0, 0, 1, 0]},
      {"space": "world", "position": [1, 0, 0, 0]}]})");
  const auto L = eyeLighting(s).lights;
  ASSERT_EQ(L.size(), 8u);
  expectNear(L[0].position(), {0, 0, -5, 1});  // the world origin, 5 in front of the eye
  expectNear(L[0].spotDirection(), {0, -1, 0});
  expectNear(L[1].position(), {0, 0, 0, 1});
  // Object (0, 0, 1) turned 90° about y is (1, 0, 0), moved to (2, 0, 0); in eye (2, 0, -5).
  expectNear(L[2].position(), {2, 0, -5, 1});
  expectNear(L[2].spotDirection(), {1, 0, 0});
  expectNear(L[3].position(), {1, 0, 0, 0});  // a direction: rotated, not moved
  expectNear(L[4].position(), {1, 0, 0, 0});
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(L[static_cast<std::size_t>(i)].enabled());
  EXPECT_FALSE(L[5].enabled());
}

// Both formats read a light with the one reader: the same keys in the same space give the same
// eye-space light, whether the object a light rides on is a scene object or an
// "object_transform".
TEST(SceneJson, LightsReadAsTheLightingFormatReadsThem) {
  const std::string keys = R"("position": [1, 2, 3, 1], "spot_direction": [0, -1, 0],
      "ambient": [0.1, 0.2, 0.3], "diffuse": [0.4, 0.5, 0.6, 0.7], "specular": [0.8, 0.9, 1],
      "spot_exponent": 7, "spot_cutoff": 40, "constant_attenuation": 2,
      "linear_attenuation": 0.5, "quadratic_attenuation": 0.25)";
  const std::string transform = R"({"translate": [1, 0, 0], "scale": [2, 2, 2]})";
  const Scene s = load(R"({"camera": {"eye": [0, 1, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "objects": [{"name": "lamp", "shape": "cube", "transform": )" +
                       transform + R"(}],
      "lights": [{"space": "world", )" +
                       keys + R"(}, {"space": "object", "object": "lamp", )" + keys +
                       R"(}, {"space": "eye", "enabled": false, )" + keys + "}]}");
  const LightingDocument doc = loadLightingState(
      R"({"view": {"look_at": {"eye": [0, 1, 5], "center": [0, 0, 0], "up": [0, 1, 0]}},
      "lights": [{"space": "world", )" +
          keys + R"(}, {"space": "object", "object_transform": )" + transform + ", " + keys +
          R"(}, {"space": "eye", "enabled": false, )" + keys + "}]}",
      "lights.json");
  EXPECT_EQ(eyeLighting(s).lights, doc.state.lights);  // the same bits
  EXPECT_FALSE(doc.state.lights[2].enabled());
  EXPECT_EQ(doc.state.lights[2].spotCutoff(), 40.0f);
}

TEST(SceneJson, Errors) {
  // file:line:column and the exact message for each path.
  EXPECT_EQ(errorOf("{\n  \"widht\": 3}"),
            "scene.json:2:3: unknown key \"widht\" at the top level (did you mean \"width\"?)");
  EXPECT_EQ(errorOf(R"({"width": 0})"),
            "scene.json:1:11: width: expected an integer in [1, 16384], got 0");
  EXPECT_EQ(errorOf(R"({"height": 2.5})"),
            "scene.json:1:12: height: expected an integer in [1, 16384], got 2.5");
  EXPECT_EQ(errorOf(R"({"width": 1, "width": 2})"),
            "scene.json:1:14: duplicate key \"width\" at the top level (first given at line 1, "
            "column 2)");
  EXPECT_EQ(errorOf(R"({"shading": "phnog"})"),
            "scene.json:1:13: shading: \"phnog\" is not one of \"flat\", \"interpolated\", "
            "\"gouraud\", \"phong\" (did you mean \"phong\"?)");
  EXPECT_EQ(errorOf(R"({"camera": {"fovy": 3}})"),
            "scene.json:1:13: unknown key \"fovy\" in camera (did you mean \"fovy_degrees\"?)");
  EXPECT_EQ(errorOf(R"({"camera": {"fovy_degrees": 180}})"),
            "scene.json:1:29: camera.fovy_degrees: expected degrees in (0, 180), got 180");
  EXPECT_EQ(errorOf(R"({"camera": {"near": 0}})"),
            "scene.json:1:21: camera.near: near = 0 is invalid for a perspective camera "
            "(expected > 0)");
  EXPECT_EQ(errorOf(R"({"camera": {"near": 2, "far": 1}})"),
            "scene.json:1:31: camera.far: far = 1 is invalid (expected > near = 2)");
  EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 0], "view_matrix": []}})"),
            "scene.json:1:31: camera takes either \"view_matrix\" or \"eye\"/\"center\"/\"up\", "
            "not both");
  EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 0], "center": [0, 0, 0]}})"),
            "scene.json:1:12: camera: eye, center and up give no view (expected center != eye "
            "and up not parallel to center - eye)");
  EXPECT_EQ(errorOf(R"({"raster": {"depth_range": [0, 2]}})"),
            "scene.json:1:32: raster.depth_range[1]: expected a number in [0, 1], got 2");
  EXPECT_EQ(errorOf(R"({"raster": {"depth_func": "lessequal"}})"),
            "scene.json:1:27: raster.depth_func: \"lessequal\" is not one of \"never\", \"less\", "
            "\"equal\", \"lequal\", \"greater\", \"notequal\", \"gequal\", \"always\"");
  EXPECT_EQ(errorOf(R"({"objects": [{}]})"),
            "scene.json:1:14: objects[0]: missing key \"shape\" or \"model\" (expected a shape "
            "name or a model path)");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "sphere"}]})"),
            "scene.json:1:24: objects[0].shape: \"sphere\" is not one of \"uvSphere\", "
            "\"icosphere\", \"cube\", \"cylinder\", \"cone\", \"torus\", \"planeGrid\", "
            "\"teapot\", \"tetrahedron\", \"octahedron\", \"dodecahedron\", \"icosahedron\" "
            "(did you mean \"uvSphere\"?)");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "params": {"sizee": 2}}]})"),
            "scene.json:1:43: unknown key \"sizee\" in objects[0].params (did you mean \"size\"?)");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "params": {"slices": 2.5}}]})"),
            "scene.json:1:53: objects[0].params.slices: expected an integer, got 2.5");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "material": "glod"}]})"),
            "scene.json:1:44: objects[0].material: unknown material \"glod\" (expected a preset "
            "such as \"brass\" or a name from \"materials\"; did you mean \"gold\"?)");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "material": {"shininess": 200}}]})"),
            "scene.json:1:58: objects[0].material.shininess: GL_SHININESS = 200 is invalid: "
            "expected [0, 128]");
  EXPECT_EQ(errorOf(R"({"objects": [{"model": "x.obj", "params": {}}]})"),
            "scene.json:1:33: \"params\" in objects[0] applies only with \"shape\"");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "texture": {}}]})"),
            "scene.json:1:43: objects[0].texture: missing key \"checker\" or \"file\" (expected a "
            "checker object or a PNG path)");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "texture": {"file": "no.png"}}]})"),
            "scene.json:1:52: objects[0].texture.file: no.png: cannot open texture file: No such "
            "file or directory");
  EXPECT_EQ(errorOf(R"({"lights": [{"space": "object"}]})"),
            "scene.json:1:13: lights[0]: missing key \"object\" (expected the index or name of "
            "the object the light rides on)");
  EXPECT_EQ(errorOf(R"({"lights": [{"object": 0}]})"),
            "scene.json:1:14: \"object\" in lights[0] applies only with \"space\": \"object\"");
  EXPECT_EQ(errorOf(R"({"objects": [{"name": "lamp", "shape": "cube"}],
    "lights": [{"space": "object", "object": "lmap"}]})"),
            "scene.json:2:46: lights[0].object: no object named \"lmap\" (did you mean "
            "\"lamp\"?)");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube"}],
    "lights": [{"space": "object", "object": 1}]})"),
            "scene.json:2:46: lights[0].object: expected an integer in [0, 0], got 1");
  EXPECT_EQ(errorOf(R"({"lights": [{"spot_cutoff": 95}]})"),
            "scene.json:1:29: lights[0].spot_cutoff: GL_SPOT_CUTOFF = 95 is invalid: expected "
            "[0, 90] or 180");
}

TEST(SceneJson, MoreErrors) {
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "model": "a.obj"}]})"),
            "scene.json:1:32: objects[0] takes either \"shape\" or \"model\", not both");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "texture": {"checker": {}, "file": "a"}}]})"),
            "scene.json:1:59: objects[0].texture takes either \"checker\" or \"file\", not both");
  EXPECT_EQ(
      errorOf(
          R"({"objects": [{"shape": "cube", "texture": {"checker": {"colors": [[1, 1, 1]]}}}]})"),
      "scene.json:1:66: objects[0].texture.checker.colors: expected 2 colours [[r, g, b, a], "
      "[r, g, b, a]], got 1 values");
  EXPECT_EQ(errorOf(R"({"raster": {"depth_range": [0]}})"),
            "scene.json:1:28: raster.depth_range: expected an array of 2 numbers [near, far], got "
            "an array of 1 values");
  EXPECT_EQ(errorOf(R"({"materials": []})"),
            "scene.json:1:15: materials: expected an object {name: material}");
  EXPECT_EQ(errorOf(R"({"lights": [{"space": "object", "object": 0}]})"),
            "scene.json:1:43: lights[0].object: there are no objects to ride on");
  EXPECT_EQ(errorOf(R"({"lights": [{"object_transform": [], "space": "object"}]})"),
            "scene.json:1:14: unknown key \"object_transform\" in lights[0] (did you mean "
            "\"object\"?)");
  EXPECT_EQ(
      errorOf(
          R"({"objects": [{"shape": "cube", "transform": {"rotate": {"angle_degrees": 1, "axis": [0, 0, 0]}}}]})"),
      "scene.json:1:85: objects[0].transform.rotate.axis: expected a non-zero axis");
  EXPECT_EQ(errorOf(R"({"camera": {"projection": "ortho"}})"),
            "scene.json:1:27: camera.projection: \"ortho\" is not one of \"perspective\", "
            "\"orthographic\"");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "material": "gold",
                                     "material": "jade"}]})"),
            "scene.json:2:38: duplicate key \"material\" in objects[0] (first given at line 1, "
            "column 32)");
}

TEST(SceneJson, BadShapeParameterReportsMakeShapesMessage) {
  const std::string e = errorOf(R"({"objects": [{"shape": "cube", "params": {"size": -1}}]})");
  EXPECT_EQ(e.rfind("scene.json:1:42: objects[0].params: ", 0), 0u) << e;
}

TEST(SceneJson, ModelPath) {
  const std::string e = errorOf(R"({"objects": [{"model": "missing.obj"}]})");
#if LIGHTLAB_HAVE_MODEL_IMPORT
  EXPECT_EQ(e, "scene.json:1:24: objects[0].model: cannot find model file \"missing.obj\"");
#else
  EXPECT_EQ(e,
            "scene.json:1:24: objects[0].model: model import not available in this build "
            "(expected a \"shape\")");
#endif
}

#if LIGHTLAB_HAVE_MODEL_IMPORT
// A model becomes one Object per part, placed by the object's transform times the part's; its
// lights follow the listed ones, placed as lights in the model's space.
TEST(SceneJson, ModelPartsAndLights) {
  const std::filesystem::path models = kExamples.parent_path() / "tests" / "data" / "models";
  const std::string text = R"({"objects": [
      {"name": "lamp", "model": "lamp.dae", "transform": {"translate": [1, 0, 0]}},
      {"name": "box", "model": "cube.obj", "material": "jade"}],
    "lights": [{"position": [0, 0, 1, 0]}]})";
  const SceneFile f = loadSceneWithSources(text, "scene.json", {}, models);
  const Scene& s = f.scene;
  ASSERT_GE(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "lamp");
  EXPECT_EQ(f.sources.objects[0].model, "lamp.dae");
  EXPECT_EQ(s.objects[0].worldFromObject[3], glm::vec4(1, 0, 0, 1));
  ASSERT_EQ(f.sources.objects[0].modelLights, (std::vector<std::size_t>{1, 2}));
  ASSERT_TRUE(s.objects[0].modelFrame);  // the model's transform: its lights' object space
  EXPECT_EQ((*s.objects[0].modelFrame)[3], glm::vec4(1, 0, 0, 1));
  const LightingState eye = eyeLighting(s);
  expectNear(eye.lights[1].position(), {1, 0, 5, 1});
  expectNear(eye.lights[2].position(), {1, 4, 0, 1});
  EXPECT_TRUE(eye.lights[2].isSpot());
  // They ride on the model (its part 0), kept in its space.
  ASSERT_GE(s.lightPlacements.size(), 3u);
  EXPECT_EQ(s.lightPlacements[1].space, LightSpace::Object);
  EXPECT_EQ(s.lightPlacements[1].object, 0u);
  const Object& box = s.objects.back();
  EXPECT_EQ(box.name, "box");
  EXPECT_EQ(box.front, findMaterialPreset("jade")->material);

  const nlohmann::json saved = save(f);
  EXPECT_EQ(saved["lights"].size(), 1u);  // the model's lights come back with the model
  EXPECT_EQ(saved["objects"].size(), 2u);
  expectSameScene(f, loadSceneWithSources(saved.dump(), "saved.json", {}, models));
}
#endif

TEST(SceneJson, Overrides) {
  const Scene s = load(R"({"objects": [{"shape": "uvSphere"}], "lights": [{}, {}]})",
                       {"camera.fovy_degrees=30", "shading=phong", "lights[1].diffuse=[1,0,0,1]",
                        "objects[0].material=gold", "width=100"});
  EXPECT_EQ(s.camera.fovyDegrees, 30.0f);
  EXPECT_EQ(s.shading, Shading::Phong);
  EXPECT_EQ(s.width, 100);
  EXPECT_EQ(s.lighting.lights[1].diffuse(), glm::vec4(1, 0, 0, 1));
  EXPECT_TRUE(s.lighting.lights[1].enabled());
  EXPECT_EQ(s.objects[0].front, findMaterialPreset("gold")->material);
  // Later overrides win.
  EXPECT_EQ(load("{}", {"width=10", "width=20"}).width, 20);
}

TEST(SceneJson, OverrideErrors) {
  EXPECT_EQ(errorOf(kSphere, {"camera.fovy=3"}),
            "--set camera.fovy=3: unknown key \"fovy\" in camera (did you mean \"fovy_degrees\"?)");
  EXPECT_EQ(errorOf(kSphere, {"camera.fovy_degrees=300"}),
            "--set camera.fovy_degrees=300: camera.fovy_degrees: expected degrees in (0, 180), "
            "got 300");
  EXPECT_EQ(errorOf(kSphere, {"shading=phnog"}),
            "--set shading=phnog: shading: \"phnog\" is not one of \"flat\", \"interpolated\", "
            "\"gouraud\", \"phong\" (did you mean \"phong\"?)");
  EXPECT_EQ(errorOf(kSphere, {"nothing"}),
            "--set nothing: expected key=value, e.g. camera.fovy_degrees=30");
  EXPECT_EQ(errorOf(kSphere, {"lights[3].diffuse=[1,0,0]"}),
            "--set lights[3].diffuse=[1,0,0]: lights[3] is out of range: lights has 0 elements");
  EXPECT_EQ(errorOf(kSphere, {"shading.x=1"}),
            "--set shading.x=1: shading: expected a string, got an object");
  EXPECT_EQ(errorOf(R"({"shading": "flat"})", {"shading.x=1"}),
            "--set shading.x=1: shading is not an object (cannot set \"x\" in it)");
  EXPECT_EQ(errorOf(kSphere, {"objects.x=1"}),
            "--set objects.x=1: objects is not an object (cannot set \"x\" in it)");
  EXPECT_EQ(errorOf(kSphere, {"objects[1]={\"shape\": \"cub\"}"}),
            "--set objects[1]={\"shape\": \"cub\"}: objects[1].shape: \"cub\" is not one of "
            "\"uvSphere\", \"icosphere\", \"cube\", \"cylinder\", \"cone\", \"torus\", "
            "\"planeGrid\", \"teapot\", \"tetrahedron\", \"octahedron\", \"dodecahedron\", "
            "\"icosahedron\" (did you mean \"cube\"?)");
  EXPECT_EQ(load(kSphere, {"objects[1]={\"shape\": \"cube\"}"}).objects.size(), 2u);
  EXPECT_EQ(errorOf(kSphere, {"a..b=1"}),
            "--set a..b=1: bad path \"a..b\" (expected keys separated by '.', with [n] for array "
            "elements)");
  // An error in the file itself still points into the file.
  EXPECT_EQ(errorOf("{\"objects\": [{\"shape\": \"cube\",\n \"color\": [1]}]}", {"width=5"}),
            "scene.json:2:11: objects[0].color: expected an array of 4 numbers [r, g, b, a] (or "
            "3: alpha = 1), got an array of 1 value");
}

// Beyond the local model (issue 26): shadows, the ray tracer's settings and optics.
TEST(SceneJson, ShadowsTraceAndOptics) {
  const Scene d = load(kSphere);
  EXPECT_EQ(d.shadows, ShadowSettings{});
  EXPECT_EQ(d.shadows.mode, ShadowMode::Off);
  EXPECT_EQ(d.trace, TraceSettings{});
  EXPECT_EQ(d.objects[0].optics, Optics{});
  EXPECT_TRUE(d.objects[0].castsShadows);
  const Scene s = load(R"({"shadows": {"mode": "map", "map_size": 1024, "bias": 0.01,
      "slope_bias": 2, "filter": "pcss", "pcf_size": 5, "cascades": 3, "scales_ambient": true},
    "trace": {"max_depth": 2, "samples": 3, "adaptive": true, "threshold": 0.1,
      "adaptive_depth": 4},
    "objects": [{"shape": "uvSphere", "casts_shadows": false,
      "optics": {"reflectance": [0.5, 0.6, 0.7], "transmittance": [0.1, 0.2, 0.3], "ior": 1.33,
        "fresnel": true}}],
    "lights": [{"shadow": {"mode": "ray", "radius": 0.25, "samples": 64}}, {}]})");
  EXPECT_EQ(s.shadows.mode, ShadowMode::Map);
  EXPECT_EQ(s.shadows.mapSize, 1024);
  EXPECT_FLOAT_EQ(s.shadows.bias, 0.01f);
  EXPECT_FLOAT_EQ(s.shadows.slopeBias, 2.0f);
  EXPECT_EQ(s.shadows.filter, ShadowFilter::Pcss);
  EXPECT_EQ(s.shadows.pcfSize, 5);
  EXPECT_EQ(s.shadows.cascades, 3);
  EXPECT_TRUE(s.shadows.scalesAmbient);
  EXPECT_EQ(s.trace.maxDepth, 2);
  EXPECT_EQ(s.trace.samples, 3);
  EXPECT_TRUE(s.trace.adaptive);
  EXPECT_FLOAT_EQ(s.trace.threshold, 0.1f);
  EXPECT_EQ(s.trace.adaptiveDepth, 4);
  EXPECT_FALSE(s.objects[0].castsShadows);
  EXPECT_EQ(s.objects[0].optics.reflectance, glm::vec3(0.5f, 0.6f, 0.7f));
  EXPECT_EQ(s.objects[0].optics.transmittance, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(s.objects[0].optics.ior, 1.33f);
  EXPECT_TRUE(s.objects[0].optics.fresnel);
  ASSERT_EQ(s.lightShadows.size(), 2u);
  const LightShadow l0 = lightShadow(s.lightShadows, 0);
  EXPECT_EQ(shadowMode(s.shadows, l0), ShadowMode::Ray);
  EXPECT_EQ(shadowMapSize(s.shadows, l0), 1024);  // the scene's
  EXPECT_FLOAT_EQ(l0.radius, 0.25f);
  EXPECT_EQ(l0.samples, 64);
  EXPECT_EQ(shadowMode(s.shadows, lightShadow(s.lightShadows, 1)), ShadowMode::Map);
  EXPECT_EQ(lightShadow(s.lightShadows, 5), LightShadow{});  // past the listed lights

  // --set reaches every field.
  const Scene o = load(kSphere, {"shadows.mode=ray", "lights[0]={\"shadow\": {\"radius\": 2}}",
                                 "objects[0].optics.ior=2", "trace.samples=4"});
  EXPECT_EQ(o.shadows.mode, ShadowMode::Ray);
  EXPECT_FLOAT_EQ(lightShadow(o.lightShadows, 0).radius, 2.0f);
  EXPECT_FLOAT_EQ(o.objects[0].optics.ior, 2.0f);
  EXPECT_EQ(o.trace.samples, 4);

  // Ranges, named where they were broken.
  EXPECT_EQ(errorOf(R"({"shadows": {"map_size": 8}})"),
            "scene.json:1:26: shadows.map_size: expected an integer in [16, 8192], got 8");
  EXPECT_EQ(errorOf(R"({"shadows": {"mode": "maps"}})"),
            "scene.json:1:22: shadows.mode: \"maps\" is not one of \"off\", \"map\", \"ray\" (did "
            "you mean \"map\"?)");
  EXPECT_EQ(
      errorOf(R"({"objects": [{"shape": "cube", "optics": {"reflectance": [0, 2, 0]}}]})"),
      "scene.json:1:62: objects[0].optics.reflectance[1]: expected a number in [0, 1], got 2");
  EXPECT_EQ(errorOf(R"({"objects": [{"shape": "cube", "optics": {"ior": 0.5}}]})"),
            "scene.json:1:50: objects[0].optics.ior: expected a number in [1, 10], got 0.5");
  EXPECT_EQ(errorOf(R"({"lights": [{"shadow": {"radius": -1}}]})"),
            "scene.json:1:35: lights[0].shadow.radius: expected a number in [0, 1000000], got -1");
  EXPECT_EQ(errorOf(R"({"trace": {"depth": 3}})"),
            "scene.json:1:12: unknown key \"depth\" in trace (expected one of \"max_depth\", "
            "\"samples\", \"adaptive\", \"threshold\", \"adaptive_depth\")");

  // Saved and read back, every field.
  const std::string text = R"({"shadows": {"mode": "map", "filter": "none"},
    "trace": {"adaptive": true},
    "objects": [{"shape": "cube", "optics": {"transmittance": [1, 1, 1]}, "casts_shadows": false}],
    "lights": [{"shadow": {"bias": 0.5, "map_size": 64}}]})";
  const SceneFile f = loadFile(text);
  expectSameScene(f, loadFile(save(f).dump()));
}

// Beyond the local model (issue 27): radiosity's settings.
TEST(SceneJson, Radiosity) {
  EXPECT_EQ(load(kSphere).radiosity, RadiositySettings{});
  const Scene s = load(R"({"radiosity": {"form_factors": "hemicube", "element_size": 40,
      "patch_levels": 1, "tolerance": 0.001, "max_shots": 500, "visibility_samples": 8,
      "hemicube": 256, "hemicubes_per_shooter": 1, "ambient": false, "specular": true}})");
  EXPECT_EQ(s.radiosity.formFactors, FormFactorMethod::Hemicube);
  EXPECT_FLOAT_EQ(s.radiosity.elementSize, 40.0f);
  EXPECT_EQ(s.radiosity.patchLevels, 1);
  EXPECT_FLOAT_EQ(s.radiosity.tolerance, 0.001f);
  EXPECT_EQ(s.radiosity.maxShots, 500);
  EXPECT_EQ(s.radiosity.visibilitySamples, 8);
  EXPECT_EQ(s.radiosity.hemicubeResolution, 256);
  EXPECT_EQ(s.radiosity.hemicubesPerShooter, 1);
  EXPECT_FALSE(s.radiosity.ambient);
  EXPECT_TRUE(s.radiosity.specular);
  EXPECT_EQ(load(kSphere, {"radiosity.max_shots=3"}).radiosity.maxShots, 3);
  const Scene a = load(R"({"radiosity": {"adaptive": true, "adaptive_threshold": 0.5,
      "adaptive_levels": 4, "hemicube": 64, "hemicube_min": 16}})");
  EXPECT_TRUE(a.radiosity.adaptive);
  EXPECT_FLOAT_EQ(a.radiosity.adaptiveThreshold, 0.5f);
  EXPECT_EQ(a.radiosity.adaptiveLevels, 4);
  EXPECT_EQ(a.radiosity.hemicubeMin, 16);
  const Scene set = load(kSphere, {"radiosity.adaptive=true", "radiosity.adaptive_levels=3",
                                   "radiosity.adaptive_threshold=0.1", "radiosity.hemicube_min=8"});
  EXPECT_TRUE(set.radiosity.adaptive);
  EXPECT_EQ(set.radiosity.adaptiveLevels, 3);
  EXPECT_FLOAT_EQ(set.radiosity.adaptiveThreshold, 0.1f);
  EXPECT_EQ(set.radiosity.hemicubeMin, 8);
  EXPECT_EQ(errorOf(R"({"radiosity": {"adaptive_levels": 7}})"),
            "scene.json:1:35: radiosity.adaptive_levels: expected an integer in [1, 6], got 7");
  EXPECT_EQ(errorOf(R"({"radiosity": {"adaptive_threshold": 0}})"),
            "scene.json:1:38: radiosity.adaptive_threshold: expected a number in (0, 100], got 0");
  EXPECT_EQ(errorOf(R"({"radiosity": {"hemicube": 64, "hemicube_min": 128}})"),
            "scene.json:1:48: radiosity.hemicube_min: expected 0 or an even integer in [8, "
            "hemicube = 64], got 128");
  EXPECT_EQ(errorOf(R"({"radiosity": {"form_factors": "hemicube", "adaptive": true}})"),
            "scene.json:1:56: radiosity.adaptive: adaptive subdivision needs \"form_factors\": "
            "\"raycast\", got hemicube");
  EXPECT_EQ(errorOf(R"({"radiosity": {"tolerance": 0}})"),
            "scene.json:1:29: radiosity.tolerance: expected a number in (0, 1], got 0");
  EXPECT_EQ(errorOf(R"({"radiosity": {"hemicube": 101}})"),
            "scene.json:1:28: radiosity.hemicube: expected an even integer in [8, 4096], got 101");
  EXPECT_EQ(errorOf(R"({"radiosity": {"hemicubes_per_shooter": 2}})"),
            "scene.json:1:41: radiosity.hemicubes_per_shooter: expected 1 or 4, got 2");
  EXPECT_EQ(errorOf(R"({"radiosity": {"form_factors": "rays"}})"),
            "scene.json:1:32: radiosity.form_factors: \"rays\" is not one of \"raycast\", "
            "\"hemicube\"");
  const SceneFile f = loadFile(R"({"radiosity": {"form_factors": "hemicube", "tolerance": 0.5}})");
  const SceneFile g = loadFile(save(f).dump());
  EXPECT_EQ(g.scene.radiosity, f.scene.radiosity);
}

// How linear values become bytes (image/hdr.h): "tone_map".
TEST(SceneJson, ToneMap) {
  EXPECT_TRUE(load(kSphere).toneMap.identity());
  const Scene s = load(R"({"tone_map": {"exposure": 2.5, "transfer": "srgb"}})");
  EXPECT_EQ(s.toneMap, (ToneMap{2.5f, ToneTransfer::Srgb}));
  EXPECT_EQ(load(kSphere, {"tone_map.exposure=0.5"}).toneMap.exposure, 0.5f);
  EXPECT_EQ(errorOf(R"({"tone_map": {"exposure": 0}})"),
            "scene.json:1:27: tone_map.exposure: expected a number in (0, 1000000], got 0");
  EXPECT_EQ(errorOf(R"({"tone_map": {"exposure": -1}})"),
            "scene.json:1:27: tone_map.exposure: expected a number in [0, 1000000], got -1");
  EXPECT_EQ(errorOf(R"({"tone_map": {"transfer": "gamma"}})"),
            "scene.json:1:27: tone_map.transfer: \"gamma\" is not one of \"linear\", \"srgb\"");
  EXPECT_EQ(errorOf(R"({"tone_map": {"exposur": 1}})").rfind("scene.json:1:15: unknown key", 0),
            0u);
  const SceneFile f = loadFile(R"({"tone_map": {"exposure": 0.25, "transfer": "srgb"}})");
  EXPECT_EQ(loadFile(save(f).dump()).scene.toneMap, f.scene.toneMap);
}

// Photon mapping's settings (issue 27).
TEST(SceneJson, Photon) {
  EXPECT_EQ(load(kSphere).photon, PhotonSettings{});
  const Scene s = load(R"({"photon": {"global_photons": 1000, "caustic_photons": 0, "nearest": 20,
      "max_radius": 5, "caustic_radius": 0.5, "gather_rays": 8, "direct_samples": 2, "seed": 7}})");
  EXPECT_EQ(s.photon.globalPhotons, 1000);
  EXPECT_EQ(s.photon.causticPhotons, 0);
  EXPECT_EQ(s.photon.nearest, 20);
  EXPECT_FLOAT_EQ(s.photon.maxRadius, 5.0f);
  EXPECT_FLOAT_EQ(s.photon.causticRadius, 0.5f);
  EXPECT_EQ(s.photon.gatherRays, 8);
  EXPECT_EQ(s.photon.directSamples, 2);
  EXPECT_EQ(s.photon.seed, 7);
  EXPECT_EQ(load(kSphere, {"photon.gather_rays=0"}).photon.gatherRays, 0);
  EXPECT_EQ(errorOf(R"({"photon": {"nearest": 0}})"),
            "scene.json:1:24: photon.nearest: expected an integer in [1, 4096], got 0");
  EXPECT_EQ(errorOf(R"({"photon": {"max_radius": -1}})"),
            "scene.json:1:27: photon.max_radius: expected a number in [0, 1000000000], got -1");
  const SceneFile f = loadFile(R"({"photon": {"global_photons": 10, "seed": 3}})");
  const SceneFile g = loadFile(save(f).dump());
  EXPECT_EQ(g.scene.photon, f.scene.photon);
  // Progressive photon mapping's keys.
  const Scene p = load(R"({"photon": {"method": "progressive", "passes": 12,
      "photons_per_pass": 3000, "alpha": 0.5, "initial_radius": 2.5}})");
  EXPECT_EQ(p.photon.method, PhotonMethod::Progressive);
  EXPECT_EQ(p.photon.passes, 12);
  EXPECT_EQ(p.photon.photonsPerPass, 3000);
  EXPECT_FLOAT_EQ(p.photon.alpha, 0.5f);
  EXPECT_FLOAT_EQ(p.photon.initialRadius, 2.5f);
  EXPECT_EQ(load(kSphere, {"photon.method=progressive", "photon.alpha=0.25"}).photon.alpha, 0.25f);
  EXPECT_EQ(errorOf(R"({"photon": {"method": "ppm"}})"),
            "scene.json:1:23: photon.method: \"ppm\" is not one of \"final_gather\", "
            "\"progressive\"");
  EXPECT_EQ(errorOf(R"({"photon": {"alpha": 1}})"),
            "scene.json:1:22: photon.alpha: expected a number in (0, 1), got 1");
  EXPECT_EQ(errorOf(R"({"photon": {"alpha": 0}})"),
            "scene.json:1:22: photon.alpha: expected a number in (0, 1), got 0");
  EXPECT_EQ(errorOf(R"({"photon": {"passes": 0}})"),
            "scene.json:1:23: photon.passes: expected an integer in [1, 1000000], got 0");
  EXPECT_EQ(
      errorOf(R"({"photon": {"photons_per_pass": 0}})"),
      "scene.json:1:33: photon.photons_per_pass: expected an integer in [1, 100000000], got 0");
  const SceneFile q = loadFile(R"({"photon": {"method": "progressive", "alpha": 0.6}})");
  EXPECT_EQ(loadFile(save(q).dump()).scene.photon, q.scene.photon);
}

// The path tracer's settings (issue 27).
TEST(SceneJson, PathTrace) {
  EXPECT_EQ(load(kSphere).pathtrace, PathTraceSettings{});
  const Scene s =
      load(R"({"pathtrace": {"samples": 256, "max_depth": 1, "roulette_depth": 5, "seed": 42}})");
  EXPECT_EQ(s.pathtrace.samples, 256);
  EXPECT_EQ(s.pathtrace.maxDepth, 1);
  EXPECT_EQ(s.pathtrace.rouletteDepth, 5);
  EXPECT_EQ(s.pathtrace.seed, 42);
  EXPECT_EQ(load(kSphere, {"pathtrace.samples=3"}).pathtrace.samples, 3);
  EXPECT_EQ(errorOf(R"({"pathtrace": {"max_depth": 0}})"),
            "scene.json:1:29: pathtrace.max_depth: expected an integer in [1, 64], got 0");
  EXPECT_EQ(errorOf(R"({"pathtrace": {"samples": 2000000}})"),
            "scene.json:1:27: pathtrace.samples: expected an integer in [1, 1048576], got 2000000");
  const SceneFile f = loadFile(R"({"pathtrace": {"samples": 9, "seed": 7}})");
  const SceneFile g = loadFile(save(f).dump());
  EXPECT_EQ(g.scene.pathtrace, f.scene.pathtrace);
}

TEST(SceneJson, RoundTrip) {
  const SceneFile a = loadDefaultSceneWithSources();
  const SceneFile b = loadFile(save(a).dump(2));
  expectSameScene(a, b);
  const SceneFile c = loadFile(R"({"camera": {"projection": "orthographic", "near": -1,
    "view_matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,-3,1]},
    "raster": {"cull": "front_and_back", "depth_range": [0.1, 0.9]},
    "objects": [{"shape": "torus", "front_material": "jade", "back_material": "ruby",
                 "params": {"inner_radius": 0.1, "sides": 5, "rings": 7}}],
    "lights": [{}, {"enabled": false}, {"space": "eye", "diffuse": [1, 0, 0]}]})");
  expectSameScene(c, loadFile(save(c).dump()));
  // Sources are one per object: a scene without them (meshes built in code) cannot be saved.
  EXPECT_THROW(saveScene(c.scene, SceneSources{}), std::invalid_argument);
}

// Light placements survive load → save → load, and eyeLighting moves each light with what it was
// fixed to: a world light stays in the world when the camera moves, an eye light stays with the
// eye, an object light follows its object.
TEST(SceneJson, LightPlacements) {
  const std::string text = R"({"camera": {"eye": [0, 0, 5], "center": [0, 0, 0]},
    "objects": [{"name": "ball", "shape": "uvSphere", "transform": {"translate": [1, 0, 0]}},
                {"name": "box", "shape": "cube", "transform": {"translate": [0, 2, 0]}}],
    "lights": [{"space": "eye", "position": [0, 0, 1, 0]},
               {"space": "world", "position": [0, 3, 0, 1], "spot_direction": [0, -1, 0],
                "spot_cutoff": 30},
               {"space": "object", "object": "box", "position": [0, 1, 0, 1]},
               {"space": "world", "position": [1, 1, 1, 0]}]})";
  SceneFile fa = loadFile(text);
  Scene& a = fa.scene;
  ASSERT_EQ(a.lightPlacements.size(), 4u);
  EXPECT_EQ(a.lightPlacements[1].space, LightSpace::World);
  EXPECT_EQ(a.lightPlacements[2].space, LightSpace::Object);
  EXPECT_EQ(a.lightPlacements[2].object, 1u);
  // Kept in their spaces; the world spot's eye-space position: the eye at z = 5 sees (0, 3, 0)
  // at (0, 3, -5).
  EXPECT_EQ(a.lighting.lights[1].position(), glm::vec4(0, 3, 0, 1));
  EXPECT_NEAR(eyeLight(a, 1).position().z, -5.0f, 1e-5f);
  const SceneFile fb = loadFile(save(fa).dump(2));
  const Scene& b = fb.scene;
  expectSameScene(fa, fb);
  ASSERT_EQ(b.lightPlacements.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b.lightPlacements[i].space, a.lightPlacements[i].space) << i;
    EXPECT_EQ(b.lighting.lights[i].position(), a.lighting.lights[i].position()) << i;
  }
  EXPECT_EQ(b.lighting.lights[3].spotDirection(), a.lighting.lights[3].spotDirection());

  // Move the camera back by 5 and the box up by 1: the lights follow with no further call.
  a.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
  a.objects[1].worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 3, 0));
  const LightingState eye = eyeLighting(a);
  EXPECT_EQ(eye.lights[0].position(), glm::vec4(0, 0, 1, 0));  // with the eye
  EXPECT_NEAR(eye.lights[1].position().z, -10.0f, 1e-5f);      // in the world
  EXPECT_NEAR(eye.lights[1].spotDirection().y, -1.0f, 1e-6f);
  EXPECT_NEAR(eye.lights[2].position().y, 4.0f, 1e-5f);  // on the box: 3 + 1
  EXPECT_NEAR(eye.lights[2].position().z, -10.0f, 1e-5f);

  // A light changed is saved in its placement's space, as changed.
  a.lighting.lights[1].setPosition(glm::vec4(7, 7, 7, 1));
  const nlohmann::json saved = save(fa);
  EXPECT_EQ(saved["lights"][1]["space"], "world");
  EXPECT_EQ(saved["lights"][1]["position"], nlohmann::json::parse("[7.0, 7.0, 7.0, 1.0]"));
  EXPECT_EQ(saved["lights"][2]["space"], "object");
  EXPECT_EQ(saved["lights"][2]["object"], 1);

  SceneFile bad = fa;
  bad.scene.lightPlacements[2].object = 9;
  EXPECT_THROW(eyeLighting(bad.scene), std::invalid_argument);
  EXPECT_THROW(save(bad), std::invalid_argument);
}

// A world light's position or spot direction not given is OpenGL's eye-space default (no
// glLightfv transformed it), however the camera moves, and is saved left out.
TEST(SceneJson, LightValuesNotGivenStayEyeDefaults) {
  SceneFile f = loadFile(R"({"camera": {"eye": [3, 1, 5], "center": [0, 0, 0]},
    "lights": [{"space": "world", "spot_cutoff": 20},
               {"space": "world", "position": [0, 4, 0, 1]}]})");
  Scene& s = f.scene;
  const Light d = Light::makeDefault(0);
  EXPECT_EQ(eyeLight(s, 0).position(), d.position());
  EXPECT_EQ(eyeLight(s, 0).spotDirection(), d.spotDirection());
  EXPECT_NE(eyeLight(s, 1).position(), glm::vec4(0, 4, 0, 1));  // placed by the view
  EXPECT_EQ(eyeLight(s, 1).spotDirection(), d.spotDirection());
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(-2, 0, 1), glm::vec3(0), glm::vec3(0, 1, 0));
  EXPECT_EQ(eyeLight(s, 0).position(), d.position());
  const nlohmann::json saved = save(f);
  EXPECT_FALSE(saved["lights"][0].contains("position"));
  EXPECT_FALSE(saved["lights"][0].contains("spot_direction"));
  EXPECT_TRUE(saved["lights"][1].contains("position"));
  const Scene again = load(saved.dump());
  EXPECT_EQ(eyeLight(again, 0).position(), d.position());
  EXPECT_EQ(eyeLight(again, 1).position(), eyeLight(s, 1).position());
}

TEST(SceneJson, DefaultScene) {
  const Scene s = defaultScene();
  ASSERT_GE(s.objects.size(), 4u);
  const SceneFile d = loadDefaultSceneWithSources();
  EXPECT_EQ(d.sources.objects[0].shape, "teapot");
  int enabled = 0, directional = 0, spots = 0;
  for (const Light& l : s.lighting.lights) {
    if (!l.enabled()) continue;
    ++enabled;
    directional += l.isDirectional() ? 1 : 0;
    spots += l.isSpot() ? 1 : 0;
  }
  EXPECT_EQ(enabled, 3);
  EXPECT_EQ(directional, 1);
  EXPECT_EQ(spots, 1);
  EXPECT_EQ(loadDefaultScene({"width=64"}).width, 64);
  EXPECT_EQ(saveScene(s, d.sources), save(d));
}

TEST(SceneJson, ExamplesLoad) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = loadSceneFile(entry.path());
    EXPECT_FALSE(s.objects.empty());
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(SceneJson, LoadFileErrors) {
  try {
    loadSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.json: cannot open file: No such file or directory");
  }
}

TEST(SceneJson, SchemaListsEveryKey) {
  std::ifstream in(kDocs / "scene.schema.json");
  ASSERT_TRUE(in);
  const nlohmann::json schema = nlohmann::json::parse(in);
  EXPECT_EQ(schema.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  std::set<std::string> seen;
  for (const SceneKeyList& list : sceneFormatKeys()) {
    const nlohmann::json::json_pointer where{std::string(list.schemaPointer)};
    ASSERT_TRUE(schema.contains(where)) << list.schemaPointer;
    const nlohmann::json& props = schema.at(where).at("properties");
    for (const std::string_view key : list.keys) {
      EXPECT_TRUE(props.contains(std::string(key))) << list.schemaPointer << ": " << key;
    }
    EXPECT_EQ(props.size(), list.keys.size()) << list.schemaPointer;
    EXPECT_EQ(schema.at(where).value("additionalProperties", true), false) << list.schemaPointer;
  }
  // The examples validate in spirit: every key they use is known (the loader checked that).
}

}  // namespace
}  // namespace lightlab

namespace lightlab {
namespace {

TEST(Scene, ValidateNamesTheObjectAndTheProblem) {
  Scene s = defaultScene();
  EXPECT_NO_THROW(validateScene(s));
  auto message = [](const Scene& bad) {
    try {
      validateScene(bad);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Scene wide = s;
  wide.width = 20000;
  EXPECT_EQ(message(wide), "scene width = 20000 is invalid: expected [1, 16384]");
  Scene noMesh = s;
  noMesh.objects[1].mesh.reset();
  EXPECT_EQ(message(noMesh), "object 1: no mesh");
  Scene badIndex = s;
  Mesh m = *s.objects[0].mesh;
  m.indices[4] = static_cast<std::uint32_t>(m.positions.size());
  badIndex.objects[0].mesh = std::make_shared<const Mesh>(m);
  EXPECT_EQ(message(badIndex),
            fmt::format("object 0: index {} at position 4 is out of range [0, {})",
                        m.positions.size(), m.positions.size()));
}

}  // namespace
}  // namespace lightlab
