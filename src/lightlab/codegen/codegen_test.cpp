// The generated call text: floats that round-trip, defaults left out (light 0's differ from the
// other lights'), light positions before / after gluLookAt / after a model transform as placed,
// front / back / front-and-back materials merged, colour material, and the substitutions noted.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/codegen/codegen.h"

namespace lightlab::codegen {
namespace {

std::shared_ptr<Mesh> triangle() {
  auto m = std::make_shared<Mesh>();
  m->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m->normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m->indices = {0, 1, 2};
  return m;
}

Scene oneLight() {
  Scene s;
  s.lighting.lights[0].setEnabled(true);
  Object o;
  o.mesh = triangle();
  o.name = "tri";
  s.objects.push_back(o);
  return s;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(CFloat, ShortestRoundTrippingConstants) {
  EXPECT_EQ(cFloat(0.4f), "0.4f");
  EXPECT_EQ(cFloat(1.0f), "1.0f");
  EXPECT_EQ(cFloat(-2.0f), "-2.0f");
  EXPECT_EQ(cFloat(-0.0f), "-0.0f");
  EXPECT_EQ(cFloat(1e-5f), "1e-05f");
  EXPECT_EQ(cFloat(0.1f), "0.1f");
  EXPECT_THROW(cFloat(std::numeric_limits<float>::infinity()), std::invalid_argument);
  EXPECT_THROW(cFloat(std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> bits;
  for (int i = 0; i < 20000; ++i) {
    const std::uint32_t b = bits(rng);
    float f;
    std::memcpy(&f, &b, sizeof f);
    if (!std::isfinite(f)) continue;
    const std::string c = cFloat(f);
    ASSERT_EQ(c.back(), 'f');
    const float back = std::strtof(c.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &f, sizeof f), 0) << c;
  }
}

TEST(LightingCalls, DefaultsAreLeftOut) {
  const std::string text = lightingCalls(oneLight());
  EXPECT_NE(text.find("glEnable(GL_LIGHTING);"), std::string::npos) << text;
  EXPECT_NE(text.find("glEnable(GL_LIGHT0);"), std::string::npos) << text;
  EXPECT_EQ(text.find("glLightfv"), std::string::npos) << text;
  EXPECT_EQ(text.find("glLightModel"), std::string::npos) << text;
  EXPECT_EQ(text.find("glMaterial"), std::string::npos) << text;
  EXPECT_EQ(text.find("glShadeModel"), std::string::npos) << text;
  EXPECT_EQ(text.find("GL_LIGHT1"), std::string::npos) << text;  // disabled lights: nothing

  CallOptions all;
  all.allParameters = true;
  const std::string full = lightingCalls(oneLight(), all);
  for (const char* call :
       {"glShadeModel(GL_SMOOTH);", "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, light_model_ambient);",
        "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);",
        "glLightfv(GL_LIGHT0, GL_DIFFUSE, light0_diffuse);",
        "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);",
        "glLightfv(GL_LIGHT0, GL_POSITION, light0_position);",
        "glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, tri_diffuse);",
        "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);"}) {
    EXPECT_NE(full.find(call), std::string::npos) << call << "\n" << full;
  }
  EXPECT_NE(full.find("static const GLfloat light0_diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};"),
            std::string::npos)
      << full;
}

TEST(LightingCalls, LightZeroAndTheOthersHaveDifferentDefaults) {
  Scene s = oneLight();
  s.lighting.lights[1].setEnabled(true);
  s.lighting.lights[1].setDiffuse(glm::vec4(1));            // light 0's default, not light 1's
  s.lighting.lights[0].setSpecular(glm::vec4(0, 0, 0, 1));  // light 1's default, not light 0's
  const std::string text = lightingCalls(s);
  EXPECT_NE(text.find("glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse);"), std::string::npos);
  EXPECT_EQ(text.find("GL_LIGHT1, GL_SPECULAR"), std::string::npos) << text;
  EXPECT_EQ(text.find("GL_LIGHT0, GL_DIFFUSE"), std::string::npos) << text;
  EXPECT_NE(text.find("glLightfv(GL_LIGHT0, GL_SPECULAR, light0_specular);"), std::string::npos);
  EXPECT_NE(text.find("static const GLfloat light0_specular[] = {0.0f, 0.0f, 0.0f, 1.0f};"),
            std::string::npos)
      << text;
}

TEST(LightingCalls, SpotAndAttenuation) {
  Scene s = oneLight();
  Light& l = s.lighting.lights[0];
  l.setPosition(glm::vec4(0, 4, 0, 1));
  l.setSpotDirection(glm::vec3(0, -1, 0));
  l.setSpotCutoff(30);
  l.setSpotExponent(8);
  l.setQuadraticAttenuation(0.05f);
  const std::string text = lightingCalls(s);
  for (const char* call : {"glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);",
                           "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);",
                           "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);",
                           "static const GLfloat light0_position[] = {0.0f, 4.0f, 0.0f, 1.0f};",
                           "static const GLfloat light0_spot_direction[] = {0.0f, -1.0f, 0.0f};"}) {
    EXPECT_NE(text.find(call), std::string::npos) << call << "\n" << text;
  }
  EXPECT_EQ(text.find("GL_LINEAR_ATTENUATION"), std::string::npos);
}

// Eye-space lights before gluLookAt, world-space ones after, object-space ones after the
// object's model transform; each with its values in its own space.
TEST(LightingCalls, PositionsStandWhereTheyArePlaced) {
  Scene s = oneLight();
  s.camera.lookAt = Camera::LookAt{{0, 2, 5}, {0, 0, 0}, {0, 1, 0}};
  s.camera.viewFromWorld =
      glm::lookAt(s.camera.lookAt->eye, s.camera.lookAt->center, s.camera.lookAt->up);
  s.objects[0].worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  for (int i = 0; i < 3; ++i) s.lighting.lights[std::size_t(i)].setEnabled(true);
  s.lightPlacements = {{LightSpace::Eye, 0}, {LightSpace::World, 0}, {LightSpace::Object, 0}};
  s.lighting.lights[1].setPosition({3, 4, 5, 1});  // in the world
  s.lighting.lights[2].setPosition({0, 1, 0, 1});  // in object 0's space
  const std::string text = lightingCalls(s);
  const std::size_t lookAt = text.find("gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);");
  const std::size_t p1 = text.find("glLightfv(GL_LIGHT1, GL_POSITION, light1_position);");
  const std::size_t push = text.find("glPushMatrix();");
  const std::size_t translate = text.find("glTranslatef(1.0f, 2.0f, 3.0f);");
  const std::size_t p2 = text.find("glLightfv(GL_LIGHT2, GL_POSITION, light2_position);");
  const std::size_t pop = text.find("glPopMatrix();");
  ASSERT_NE(lookAt, std::string::npos) << text;
  ASSERT_NE(p1, std::string::npos) << text;
  ASSERT_NE(p2, std::string::npos) << text;
  // Light 0 is at its eye-space default: no call, and nothing before gluLookAt sets it.
  EXPECT_EQ(text.find("GL_LIGHT0, GL_POSITION"), std::string::npos) << text;
  EXPECT_LT(lookAt, p1);
  EXPECT_LT(p1, push);
  EXPECT_LT(push, translate);
  EXPECT_LT(translate, p2);
  EXPECT_LT(p2, pop);
  EXPECT_NE(text.find("light1_position[] = {3.0f, 4.0f, 5.0f, 1.0f};"), std::string::npos);
  EXPECT_NE(text.find("light2_position[] = {0.0f, 1.0f, 0.0f, 1.0f};"), std::string::npos);

  // An eye-space light that is not at the default: before gluLookAt.
  s.lighting.lights[0].setPosition(glm::vec4(1, 1, 1, 0));
  const std::string moved = lightingCalls(s);
  const std::size_t p0 = moved.find("glLightfv(GL_LIGHT0, GL_POSITION, light0_position);");
  ASSERT_NE(p0, std::string::npos) << moved;
  EXPECT_LT(p0, moved.find("gluLookAt("));

  // Without GLU: the exact view matrix, the gluLookAt call in a comment.
  CallOptions exact;
  exact.glu = false;
  const std::string noGlu = lightingCalls(s, exact);
  EXPECT_NE(noGlu.find("glMultMatrixf(viewFromWorld); /* = gluLookAt(0.0, 2.0, 5.0"),
            std::string::npos)
      << noGlu;

  // The camera moved: the world light's call stays after the view, with the same values.
  s.camera.viewFromWorld = glm::translate(s.camera.viewFromWorld, glm::vec3(0.5f, 0, 0));
  const std::string after = lightingCalls(s);
  EXPECT_LT(after.find("glMultMatrixf(viewFromWorld)"), after.find("GL_LIGHT1, GL_POSITION"))
      << after;
  EXPECT_NE(after.find("light1_position[] = {3.0f, 4.0f, 5.0f, 1.0f};"), std::string::npos);
}

// A world light's position never given is OpenGL's eye-space default: written in the world, it
// is that default carried back through the view (what gives the same eye-space light).
TEST(LightingCalls, PositionNotGivenIsCarriedIntoItsSpace) {
  Scene s = oneLight();
  s.camera.viewFromWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -5));
  s.lightPlacements = {{LightSpace::World, 0, false, true}};
  s.lighting.lights[0].setPosition({0, 0, 1, 0});  // the default, in eye space
  s.camera.viewFromWorld = glm::rotate(s.camera.viewFromWorld, 1.0f, glm::vec3(0, 1, 0));
  const std::string text = lightingCalls(s);
  const glm::vec4 world = glm::inverse(s.camera.viewFromWorld) * glm::vec4(0, 0, 1, 0);
  EXPECT_NEAR(world.x, -0.841471f, 1e-5f);
  EXPECT_NE(text.find("light0_position[] = {-0.84147"), std::string::npos) << text;
}

TEST(LightingCalls, BadObjectPlacementThrows) {
  Scene s = oneLight();
  s.lightPlacements = {{LightSpace::Object, 5}};
  EXPECT_THROW(lightingCalls(s), std::invalid_argument);
}

TEST(LightingCalls, MaterialsMergeFrontAndBack) {
  Scene s = oneLight();
  Object& o = s.objects[0];
  o.front.setDiffuse(glm::vec4(1, 0, 0, 1));
  o.back = o.front;
  std::string text = lightingCalls(s);
  EXPECT_NE(text.find("glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, tri_diffuse);"),
            std::string::npos)
      << text;
  EXPECT_EQ(count(text, "glMaterial"), 1u) << text;

  // One-sided lighting never reads the back material: only GL_FRONT.
  o.back = Material();
  text = lightingCalls(s);
  EXPECT_NE(text.find("glMaterialfv(GL_FRONT, GL_DIFFUSE, tri_front_diffuse);"), std::string::npos)
      << text;
  EXPECT_EQ(count(text, "glMaterial"), 1u) << text;

  // Two-sided: each face its own.
  s.lighting.model.twoSide = true;
  o.back.setDiffuse(glm::vec4(0, 0, 1, 1));
  o.back.setShininess(10);
  o.front.setShininess(10);
  text = lightingCalls(s);
  EXPECT_NE(text.find("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);"), std::string::npos);
  EXPECT_NE(text.find("glMaterialfv(GL_FRONT, GL_DIFFUSE, tri_front_diffuse);"), std::string::npos);
  EXPECT_NE(text.find("glMaterialfv(GL_BACK, GL_DIFFUSE, tri_back_diffuse);"), std::string::npos);
  EXPECT_NE(text.find("glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);"), std::string::npos)
      << text;

  // A second object with the same material sets nothing; a third with the default resets.
  Object second = o;
  second.name = "second";
  Object third;
  third.mesh = triangle();
  third.name = "third";
  s.objects.push_back(second);
  s.objects.push_back(third);
  text = lightingCalls(s);
  const std::size_t at2 = text.find("/* object 1 \"second\" */");
  const std::size_t at3 = text.find("/* object 2 \"third\" */");
  ASSERT_NE(at2, std::string::npos);
  ASSERT_NE(at3, std::string::npos);
  EXPECT_EQ(count(text.substr(at2, at3 - at2), "glMaterial"), 0u) << text;
  const std::string thirdCalls = text.substr(at3);
  EXPECT_NE(thirdCalls.find("glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, third_diffuse);"),
            std::string::npos)
      << text;
  EXPECT_NE(thirdCalls.find("glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);"),
            std::string::npos);
}

TEST(LightingCalls, ColorMaterial) {
  Scene s = oneLight();
  s.objects[0].colorMaterial = {true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};
  s.objects[0].color = glm::vec4(0.2f, 0.4f, 0.8f, 1);
  std::string text = lightingCalls(s);
  EXPECT_EQ(text.find("glColorMaterial("), std::string::npos) << text;  // GL's default
  EXPECT_NE(text.find("glEnable(GL_COLOR_MATERIAL);"), std::string::npos) << text;
  EXPECT_NE(text.find("glColor4f(0.2f, 0.4f, 0.8f, 1.0f);"), std::string::npos) << text;

  s.objects[0].colorMaterial = {true, Face::Front, ColorMaterialMode::Diffuse};
  Object plain;
  plain.mesh = triangle();
  plain.name = "plain";
  s.objects.push_back(plain);
  text = lightingCalls(s);
  const std::size_t cm = text.find("glColorMaterial(GL_FRONT, GL_DIFFUSE);");
  const std::size_t on = text.find("glEnable(GL_COLOR_MATERIAL);");
  ASSERT_NE(cm, std::string::npos) << text;
  EXPECT_LT(cm, on);
  // The next object: colour material off, and its diffuse set again (drawing changed it).
  const std::string next = text.substr(text.find("/* object 1 \"plain\" */"));
  EXPECT_NE(next.find("glDisable(GL_COLOR_MATERIAL);"), std::string::npos) << text;
  EXPECT_NE(next.find("glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, plain_diffuse);"),
            std::string::npos)
      << text;
  EXPECT_EQ(next.find("GL_AMBIENT"), std::string::npos) << text;
}

TEST(LightingCalls, ShadingAndSubstitutions) {
  Scene s = oneLight();
  EXPECT_TRUE(substitutions(s).empty());
  s.shading = Shading::Flat;
  EXPECT_NE(lightingCalls(s).find("glShadeModel(GL_FLAT);"), std::string::npos);
  EXPECT_TRUE(substitutions(s).empty());
  s.shading = Shading::Phong;
  s.variant = LightingVariant::Textbook;
  ASSERT_EQ(substitutions(s).size(), 2u);
  EXPECT_NE(substitutions(s)[0].find("Phong"), std::string::npos);
  const Scene r = representable(s);
  EXPECT_EQ(r.shading, Shading::Gouraud);
  EXPECT_EQ(r.variant, LightingVariant::OpenGL);
  EXPECT_NE(lightingCalls(s).find("Phong shading is not OpenGL 1.x"), std::string::npos);
  EXPECT_NE(cProgram(s).find(" * - Phong shading:"), std::string::npos);
}

// Beyond the local model: shadows and the ray tracer's optics are named, and left out.
TEST(LightingCalls, ShadowsAndOpticsAreNotOpenGL1) {
  Scene s = oneLight();
  s.objects.push_back(s.objects[0]);
  s.shadows.mode = ShadowMode::Map;
  s.lighting.lights[0].setEnabled(false);  // no enabled light casts a shadow: nothing to say
  EXPECT_TRUE(substitutions(s).empty());
  s.lighting.lights[0].setEnabled(true);
  s.lightShadows.assign(1, LightShadow{});
  s.lightShadows[0].mode = ShadowMode::Off;  // the one light's own mode wins
  EXPECT_TRUE(substitutions(s).empty());
  s.lightShadows[0].mode = ShadowMode::Ray;
  s.objects[1].optics.transmittance = glm::vec3(0.9f);
  const std::vector<std::string> notes = substitutions(s);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("Shadows"), std::string::npos);
  EXPECT_NE(notes[1].find("Object 1: mirror reflection and refraction"), std::string::npos);
  const Scene r = representable(s);
  EXPECT_TRUE(substitutions(r).empty());
  EXPECT_EQ(r.objects[1].optics, Optics{});
  EXPECT_NE(cProgram(s).find(" * - Shadows (shadow maps, shadow rays)"), std::string::npos);
}

TEST(CProgram, ObjectNamesBecomeIdentifiers) {
  Scene s = oneLight();
  s.objects[0].name = "diffuse sphere";
  s.objects.push_back(s.objects[0]);
  s.objects.push_back(s.objects[0]);
  s.objects[2].name = "9 lives */ oops";
  const std::string text = cProgram(s);
  EXPECT_NE(text.find("static const GLfloat diffuse_sphere_positions[9]"), std::string::npos);
  EXPECT_NE(text.find("static const GLfloat diffuse_sphere_2_positions[9]"), std::string::npos);
  EXPECT_NE(text.find("static const GLfloat object2_positions[9]"), std::string::npos);
  EXPECT_EQ(text.find("lives */"), std::string::npos);
}

TEST(CProgram, ExactMatricesNeedNoGlu) {
  Scene s = oneLight();
  s.camera.lookAt = Camera::LookAt{{0, 2, 5}, {0, 0, 0}, {0, 1, 0}};
  s.camera.viewFromWorld =
      glm::lookAt(s.camera.lookAt->eye, s.camera.lookAt->center, s.camera.lookAt->up);
  ProgramOptions exact;
  exact.calls.glu = false;
  const std::string text = cProgram(s, exact);
  EXPECT_EQ(text.find("#include <GL/glu.h>"), std::string::npos);
  EXPECT_NE(text.find("glLoadMatrixf(clipFromView); /* = gluPerspective(45.0, (double)WIDTH / "
                      "HEIGHT, 0.1, 100.0)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("glMultMatrixf(viewFromWorld);"), std::string::npos);
  const std::string glu = cProgram(s);
  EXPECT_NE(glu.find("#include <GL/glu.h>"), std::string::npos);
  EXPECT_NE(glu.find("  gluPerspective(45.0, (double)WIDTH / HEIGHT, 0.1, 100.0);"),
            std::string::npos);
  EXPECT_NE(glu.find("  gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);"),
            std::string::npos);
  s.camera.projection = Projection::Orthographic;
  s.width = 200;
  s.height = 100;
  EXPECT_NE(cProgram(s).find("glOrtho(-2.0, 2.0, -1.0, 1.0, 0.1, 100.0);"), std::string::npos);
}

TEST(CProgram, ObjectsWithoutTrianglesDrawNothing) {
  Scene s = oneLight();
  auto empty = std::make_shared<Mesh>();
  s.objects[0].mesh = empty;
  s.objects[0].texture =
      std::make_shared<Texture>(checkerTexture(2, 2, glm::u8vec4(255), glm::u8vec4(0, 0, 0, 255)));
  const std::string text = cProgram(s);
  EXPECT_NE(text.find("/* object 0 \"tri\": no triangles, nothing to draw */"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("tri_"), std::string::npos) << text;
}

TEST(CProgram, RejectsInconsistentMeshes) {
  Scene s = oneLight();
  auto m = std::make_shared<Mesh>(*triangle());
  m->indices = {0, 1, 3};
  s.objects[0].mesh = m;
  EXPECT_THROW(cProgram(s), std::invalid_argument);
}

}  // namespace
}  // namespace lightlab::codegen
