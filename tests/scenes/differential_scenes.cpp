#include "differential_scenes.h"

#include <cmath>
#include <memory>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/render/test_shapes.h"

namespace lightlab::testing {

Scene base(Shading shading) {
  Scene s;
  s.width = s.height = 128;
  s.clearColor = glm::vec4(0, 0, 0, 0);  // alpha 0 marks uncovered pixels
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0.5f, 3.5f), glm::vec3(0), glm::vec3(0, 1, 0));
  s.shading = shading;
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(glm::vec4(1, 1, 1, 0));
  return s;
}

Object sphere(int slices, int stacks, glm::vec3 at, float r) {
  Object o;
  o.mesh = uvSphere(r, slices, stacks);
  o.worldFromObject = glm::translate(glm::mat4(1.0f), at);
  o.front.setDiffuse(glm::vec4(0.7f, 0.5f, 0.3f, 1));
  o.front.setSpecular(glm::vec4(0.6f, 0.6f, 0.6f, 1));
  o.front.setShininess(30.0f);
  o.back.setDiffuse(glm::vec4(0.2f, 0.6f, 0.9f, 1));
  return o;
}

Object openHemisphere() {
  Object o = sphere(32, 16);
  o.worldFromObject = glm::rotate(glm::mat4(1.0f), -1.2f, glm::vec3(1, 0, 0));
  auto open = std::make_shared<Mesh>(*o.mesh);
  open->indices.resize(open->indices.size() / 2);  // half the sphere: the inside shows
  o.mesh = open;
  return o;
}

std::vector<NamedScene> rasterScenes() {
  std::vector<NamedScene> v;
  auto add = [&](std::string name, std::function<Scene()> f) {
    v.push_back({std::move(name), std::move(f)});
  };
  for (const Shading shading : {Shading::Flat, Shading::Interpolated, Shading::Gouraud}) {
    const std::string n(nameOf(kShadingNames, shading));
    add(n + "_directional_coarse", [=] {
      Scene s = base(shading);
      s.objects.push_back(sphere(12, 6));
      return s;
    });
    add(n + "_directional_fine", [=] {
      Scene s = base(shading);
      s.objects.push_back(sphere(48, 24));
      return s;
    });
  }
  add("gouraud_point_attenuated", [] {
    Scene s = base(Shading::Gouraud);
    Light& l = s.lighting.lights[0];
    l.setPosition(glm::vec4(1.5f, 1.0f, 0.5f, 1));
    l.setConstantAttenuation(0.5f);
    l.setLinearAttenuation(0.3f);
    l.setQuadraticAttenuation(0.1f);
    s.objects.push_back(sphere(32, 16));
    return s;
  });
  add("gouraud_spot", [] {
    Scene s = base(Shading::Gouraud);
    Light& l = s.lighting.lights[0];
    l.setPosition(glm::vec4(0, 0, 0, 1));
    l.setSpotDirection(glm::vec3(0, -0.05f, -1));
    l.setSpotCutoff(12.0f);
    l.setSpotExponent(8.0f);
    Object floor;
    floor.mesh = grid(3.0f, 24);
    floor.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4));
    s.objects.push_back(floor);
    return s;
  });
  add("gouraud_eight_lights", [] {
    Scene s = base(Shading::Gouraud);
    const glm::vec4 colors[8] = {{1, 0, 0, 1},          {0, 1, 0, 1},   {0, 0, 1, 1},
                                 {1, 1, 0, 1},          {0, 1, 1, 1},   {1, 0, 1, 1},
                                 {0.5f, 0.5f, 0.5f, 1}, {1, 0.5f, 0, 1}};
    for (int i = 0; i < 8; ++i) {
      Light& l = s.lighting.lights[std::size_t(i)];
      l.setEnabled(true);
      const float a = float(i) * 0.785f;
      l.setPosition(i % 2 ? glm::vec4(std::cos(a), std::sin(a), 1, 0)
                          : glm::vec4(2 * std::cos(a), 2 * std::sin(a), 0, 1));
      l.setDiffuse(colors[i] * 0.5f);
      l.setSpecular(colors[i]);
    }
    s.objects.push_back(sphere(40, 20));
    return s;
  });
  add("gouraud_local_viewer", [] {
    Scene s = base(Shading::Gouraud);
    s.lighting.model.localViewer = true;
    s.objects.push_back(sphere(40, 20));
    return s;
  });
  add("gouraud_two_sided_open", [] {
    // The upper hemisphere, its opening turned towards the viewer: the inside is back-facing.
    Scene s = base(Shading::Gouraud);
    s.lighting.model.twoSide = true;
    s.objects.push_back(openHemisphere());
    return s;
  });
  add("gouraud_two_sided_culled", [] {
    Scene s = base(Shading::Gouraud);
    s.lighting.model.twoSide = true;
    s.raster.cull = CullMode::Back;
    s.objects.push_back(openHemisphere());
    return s;
  });
  add("gouraud_color_material", [] {
    Scene s = base(Shading::Gouraud);
    Object o = sphere(32, 16);
    auto colored = std::make_shared<Mesh>(*o.mesh);
    for (const glm::vec3& p : colored->positions) {
      colored->colors.emplace_back(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f - 0.5f * p.z, 1);
    }
    o.mesh = colored;
    o.colorMaterial = {true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};
    s.objects.push_back(o);
    return s;
  });
  add("gouraud_separate_specular", [] {
    Scene s = base(Shading::Gouraud);
    s.lighting.model.colorControl = ColorControl::SeparateSpecularColor;
    s.objects.push_back(sphere(40, 20));
    return s;
  });
  add("gouraud_near_plane_clip", [] {
    Scene s = base(Shading::Gouraud);
    s.camera.viewFromWorld =
        glm::lookAt(glm::vec3(0, 0.3f, 0), glm::vec3(0, 0.3f, -1), glm::vec3(0, 1, 0));
    Object floor;
    floor.mesh = grid(10.0f, 8);
    floor.worldFromObject = glm::rotate(glm::mat4(1.0f), -1.5707963f, glm::vec3(1, 0, 0));
    s.lighting.lights[0].setPosition(glm::vec4(0.2f, 1, 0.3f, 0));
    s.objects.push_back(floor);
    return s;
  });
  add("gouraud_wide_fov", [] {
    Scene s = base(Shading::Gouraud);
    s.camera.fovyDegrees = 110.0f;
    s.camera.viewFromWorld =
        glm::lookAt(glm::vec3(0, 0.3f, 1.2f), glm::vec3(0), glm::vec3(0, 1, 0));
    s.objects.push_back(sphere(32, 16, glm::vec3(-0.9f, 0, 0), 0.7f));
    s.objects.push_back(sphere(32, 16, glm::vec3(0.9f, 0, 0), 0.7f));
    return s;
  });
  add("gouraud_narrow_fov", [] {
    Scene s = base(Shading::Gouraud);
    s.camera.fovyDegrees = 12.0f;
    s.objects.push_back(sphere(64, 32, glm::vec3(0), 0.3f));
    return s;
  });
  add("flat_overlapping_depth", [] {
    Scene s = base(Shading::Flat);
    s.objects.push_back(sphere(16, 8, glm::vec3(-0.4f, 0, 0), 0.9f));
    s.objects.push_back(sphere(16, 8, glm::vec3(0.5f, 0.1f, -0.3f), 0.9f));
    return s;
  });
  add("gouraud_orthographic", [] {
    Scene s = base(Shading::Gouraud);
    s.camera.projection = Projection::Orthographic;
    s.camera.orthoHalfHeight = 1.3f;
    s.camera.nearPlane = 0.5f;
    s.camera.farPlane = 10.0f;
    s.objects.push_back(sphere(32, 16));
    return s;
  });
  add("gouraud_rescale_normal", [] {
    Scene s = base(Shading::Gouraud);
    s.raster.normalize = false;
    s.raster.rescaleNormal = true;
    Object o = sphere(32, 16);
    o.worldFromObject = glm::scale(glm::mat4(1.0f), glm::vec3(0.6f));
    s.objects.push_back(o);
    return s;
  });
  add("flat_depth_greater", [] {
    // glDepthFunc(GL_GREATER) with glClearDepth(0): the farthest surface wins.
    Scene s = base(Shading::Flat);
    s.raster.depthFunc = DepthFunc::Greater;
    s.raster.clearDepth = 0.0f;
    s.objects.push_back(sphere(16, 8, glm::vec3(-0.4f, 0, 0), 0.9f));
    s.objects.push_back(sphere(16, 8, glm::vec3(0.5f, 0.1f, -0.3f), 0.9f));
    return s;
  });
  add("flat_depth_range_reversed", [] {
    // glDepthRange(1, 0) with GL_GREATER: the nearest surface wins again.
    Scene s = base(Shading::Flat);
    s.raster.depthFunc = DepthFunc::Greater;
    s.raster.clearDepth = 0.0f;
    s.raster.depthNear = 1.0f;
    s.raster.depthFar = 0.0f;
    s.objects.push_back(sphere(16, 8, glm::vec3(-0.4f, 0, 0), 0.9f));
    s.objects.push_back(sphere(16, 8, glm::vec3(0.5f, 0.1f, -0.3f), 0.9f));
    return s;
  });
  add("gouraud_triangle_through_near_plane", [] {
    // One large triangle from behind the eye to far in front: clipped at the near plane.
    Scene s = base(Shading::Gouraud);
    s.camera.viewFromWorld = glm::mat4(1.0f);
    s.lighting.lights[0].setPosition(glm::vec4(0, 1, 0.5f, 0));
    auto m = std::make_shared<Mesh>();
    m->positions = {{-3, -1, 2}, {3, -1, 2}, {0, -1, -12}};
    m->normals = {{-0.5f, 1, 0.6f}, {0.6f, 1, 0}, {0, 0.3f, 1}};
    m->indices = {0, 1, 2};
    Object o;
    o.mesh = m;
    s.objects.push_back(o);
    return s;
  });
  auto checker = [](TextureFilter f, TextureWrap w) {
    auto t = std::make_shared<Texture>(
        checkerTexture(16, 4, glm::u8vec4(230, 200, 60, 255), glm::u8vec4(40, 90, 200, 128)));
    t->filter = f;
    t->wrapS = t->wrapT = w;
    return t;
  };
  auto texturedFloor = [=](TextureFilter f, TextureWrap w, TexEnvMode mode, float repeat) {
    Scene s = base(Shading::Gouraud);
    s.lighting.lights[0].setPosition(glm::vec4(0.3f, 1, 0.5f, 0));
    Object floor;
    auto mesh = std::make_shared<Mesh>(*grid(3.0f, 6));
    for (glm::vec2& uv : mesh->texcoords) uv = uv * repeat - glm::vec2(0.1f);
    floor.mesh = mesh;
    floor.worldFromObject = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.8f, -1)),
                                        -1.2f, glm::vec3(1, 0, 0));
    floor.texture = checker(f, w);
    floor.texEnv = mode;
    s.objects.push_back(floor);
    return s;
  };
  add("texture_nearest_repeat_modulate", [=] {
    return texturedFloor(TextureFilter::Nearest, TextureWrap::Repeat, TexEnvMode::Modulate, 3);
  });
  add("texture_linear_repeat_modulate", [=] {
    return texturedFloor(TextureFilter::Linear, TextureWrap::Repeat, TexEnvMode::Modulate, 3);
  });
  add("texture_linear_clamp_replace", [=] {
    return texturedFloor(TextureFilter::Linear, TextureWrap::ClampToEdge, TexEnvMode::Replace,
                         1.4f);
  });
  add("texture_nearest_clamp_decal", [=] {
    return texturedFloor(TextureFilter::Nearest, TextureWrap::ClampToEdge, TexEnvMode::Decal, 1);
  });
  for (auto [control, name] :
       {std::pair{ColorControl::SingleColor, "single_color"},
        std::pair{ColorControl::SeparateSpecularColor, "separate_specular"}}) {
    // The lecture's COLOR_CONTROL slide: separate specular keeps highlights white over a texture.
    add(std::string("texture_sphere_") + name, [=] {
      Scene s = base(Shading::Gouraud);
      s.lighting.model.colorControl = control;
      Object o = sphere(48, 24);
      o.front.setDiffuse(glm::vec4(1));
      o.front.setSpecular(glm::vec4(1));
      o.texture = checker(TextureFilter::Linear, TextureWrap::Repeat);
      s.objects.push_back(o);
      return s;
    });
  }
  return v;
}

std::vector<NamedScene> phongScenes() {
  std::vector<NamedScene> v;
  auto add = [&](std::string name, std::function<Scene()> f) {
    v.push_back({std::move(name), std::move(f)});
  };
  add("phong_directional_coarse", [] {
    Scene s = base(Shading::Phong);
    s.objects.push_back(sphere(12, 6));
    return s;
  });
  add("phong_directional_fine", [] {
    Scene s = base(Shading::Phong);
    s.objects.push_back(sphere(48, 24));
    return s;
  });
  add("phong_point_attenuated", [] {
    Scene s = base(Shading::Phong);
    Light& l = s.lighting.lights[0];
    l.setPosition(glm::vec4(1.5f, 1.0f, 0.5f, 1));
    l.setConstantAttenuation(0.5f);
    l.setLinearAttenuation(0.3f);
    l.setQuadraticAttenuation(0.1f);
    s.objects.push_back(sphere(32, 16));
    return s;
  });
  add("phong_spot", [] {
    // A 12° spot from the eye on a coarse floor: the disc falls between the vertices, so only
    // per-pixel lighting shows it.
    Scene s = base(Shading::Phong);
    Light& l = s.lighting.lights[0];
    l.setPosition(glm::vec4(0, 0, 0, 1));
    l.setSpotDirection(glm::vec3(0, -0.05f, -1));
    l.setSpotCutoff(12.0f);
    l.setSpotExponent(8.0f);
    Object floor;
    floor.mesh = grid(3.0f, 24);
    floor.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4));
    s.objects.push_back(floor);
    return s;
  });
  add("phong_eight_lights", [] {
    Scene s = base(Shading::Phong);
    const glm::vec4 colors[8] = {{1, 0, 0, 1},          {0, 1, 0, 1},   {0, 0, 1, 1},
                                 {1, 1, 0, 1},          {0, 1, 1, 1},   {1, 0, 1, 1},
                                 {0.5f, 0.5f, 0.5f, 1}, {1, 0.5f, 0, 1}};
    for (int i = 0; i < 8; ++i) {
      Light& l = s.lighting.lights[std::size_t(i)];
      l.setEnabled(true);
      const float a = float(i) * 0.785f;
      l.setPosition(i % 2 ? glm::vec4(std::cos(a), std::sin(a), 1, 0)
                          : glm::vec4(2 * std::cos(a), 2 * std::sin(a), 0, 1));
      l.setDiffuse(colors[i] * 0.5f);
      l.setSpecular(colors[i]);
      if (i == 3) {  // one spot among them, directional: the spot applies to it too
        l.setSpotDirection(glm::vec3(-0.2f, -0.1f, -1));
        l.setSpotCutoff(60.0f);
        l.setSpotExponent(2.0f);
      }
    }
    s.objects.push_back(sphere(40, 20));
    return s;
  });
  add("phong_local_viewer", [] {
    Scene s = base(Shading::Phong);
    s.lighting.model.localViewer = true;
    s.objects.push_back(sphere(40, 20));
    return s;
  });
  add("phong_two_sided_open", [] {
    Scene s = base(Shading::Phong);
    s.lighting.model.twoSide = true;
    s.objects.push_back(openHemisphere());
    return s;
  });
  add("phong_one_sided_open", [] {
    // One-sided: the inside is lit with the front material and the outward normal.
    Scene s = base(Shading::Phong);
    s.objects.push_back(openHemisphere());
    return s;
  });
  add("phong_color_material", [] {
    Scene s = base(Shading::Phong);
    Object o = sphere(32, 16);
    auto colored = std::make_shared<Mesh>(*o.mesh);
    for (const glm::vec3& p : colored->positions) {
      colored->colors.emplace_back(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f - 0.5f * p.z, 1);
    }
    o.mesh = colored;
    o.colorMaterial = {true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};
    s.objects.push_back(o);
    return s;
  });
  add("phong_separate_specular", [] {
    Scene s = base(Shading::Phong);
    s.lighting.model.colorControl = ColorControl::SeparateSpecularColor;
    s.objects.push_back(sphere(40, 20));
    return s;
  });
  add("phong_wide_fov", [] {
    Scene s = base(Shading::Phong);
    s.camera.fovyDegrees = 110.0f;
    s.camera.viewFromWorld =
        glm::lookAt(glm::vec3(0, 0.3f, 1.2f), glm::vec3(0), glm::vec3(0, 1, 0));
    s.objects.push_back(sphere(32, 16, glm::vec3(-0.9f, 0, 0), 0.7f));
    s.objects.push_back(sphere(32, 16, glm::vec3(0.9f, 0, 0), 0.7f));
    return s;
  });
  add("phong_rescale_normal", [] {
    Scene s = base(Shading::Phong);
    s.raster.normalize = false;
    s.raster.rescaleNormal = true;
    Object o = sphere(32, 16);
    o.worldFromObject = glm::scale(glm::mat4(1.0f), glm::vec3(0.6f));
    s.objects.push_back(o);
    return s;
  });
  return v;
}

}  // namespace lightlab::testing
