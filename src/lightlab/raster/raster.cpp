#include "lightlab/raster/raster.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/raster/pipeline.h"

namespace lightlab::raster {
namespace {


// The vertex stage for every object of the scene, each triangle submitted to one pipeline.
void submitObject(const Scene& scene, std::size_t objectIndex, Pipeline& pipeline) {
  const Object& obj = scene.objects[objectIndex];
  const Mesh& mesh = *obj.mesh;
  auto lighting = std::make_shared<LightingState>(scene.lighting);
  lighting->front = obj.front;
  lighting->back = obj.back;
  lighting->colorMaterial = obj.colorMaterial;

  PipelineState state;
  state.viewport = {0, 0, scene.width, scene.height};
  state.depthNear = scene.raster.depthNear;
  state.depthFar = scene.raster.depthFar;
  state.depthTest = scene.raster.depthTest;
  state.depthFunc = scene.raster.depthFunc;
  state.cull = scene.raster.cull;
  state.frontFace = scene.raster.frontFace;
  state.twoSide = scene.lighting.model.twoSide;
  state.shadeMode = scene.shading == Shading::Flat    ? ShadeMode::Flat
                    : scene.shading == Shading::Phong ? ShadeMode::PerPixel
                                                      : ShadeMode::Smooth;
  state.variant = scene.variant;
  if (scene.shading == Shading::Phong) state.lighting = lighting;
  state.texture = obj.texture;
  state.texEnv = obj.texEnv;
  pipeline.setState(state);

  const float aspect = float(scene.width) / float(scene.height);
  const glm::mat4 viewFromObject = scene.camera.viewFromWorld * obj.worldFromObject;
  const glm::mat4 clipFromView = scene.camera.clipFromView(aspect);
  const NormalTransform nt =
      makeNormalTransform(viewFromObject, scene.raster.normalize, scene.raster.rescaleNormal);
  const bool perVertexLighting =
      scene.shading == Shading::Flat || scene.shading == Shading::Gouraud;

  auto makeVertex = [&](std::uint32_t i, const glm::vec3& nObject) {
    PipelineVertex v;
    const glm::vec4 pEye = viewFromObject * glm::vec4(mesh.positions[i], 1.0f);
    v.pEye = glm::vec3(pEye);
    v.clip = clipFromView * pEye;
    v.nEye = transformNormal(nt, nObject);
    v.color = mesh.colors.empty() ? obj.color : mesh.colors[i];
    v.st = mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[i];
    if (scene.shading != Shading::Phong) {
      const ShadeResult r = shade(*lighting, v.pEye, v.nEye, v.color, scene.variant);
      v.front = r.front.primary;
      v.back = r.back.primary;
      v.frontSecondary = glm::vec3(r.front.secondary);
      v.backSecondary = glm::vec3(r.back.secondary);
    }
    return v;
  };

  std::vector<PipelineVertex> shared;
  if (perVertexLighting) {
    shared.reserve(mesh.positions.size());
    for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) {
      shared.push_back(makeVertex(i, mesh.normals[i]));
    }
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    // OpenGL's flat shading takes the last vertex's colour (the provoking vertex).
    if (perVertexLighting) {
      pipeline.triangle(shared[i0], shared[i1], shared[i2], 2);
    } else if (scene.shading == Shading::Interpolated) {
      // The polygon's own normal (lecture: a continuous surface then still looks faceted).
      const glm::vec3 faceNormal = glm::cross(mesh.positions[i1] - mesh.positions[i0],
                                              mesh.positions[i2] - mesh.positions[i0]);
      const float len = glm::length(faceNormal);
      const glm::vec3 n = len > 0.0f ? faceNormal / len : glm::vec3(0.0f);
      pipeline.triangle(makeVertex(i0, n), makeVertex(i1, n), makeVertex(i2, n), 2);
    } else {
      pipeline.triangle(makeVertex(i0, mesh.normals[i0]), makeVertex(i1, mesh.normals[i1]),
                        makeVertex(i2, mesh.normals[i2]), 2);
    }
  }
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
  validateScene(scene);
  Framebuffer framebuffer(scene.width, scene.height);
  framebuffer.clearColor(scene.clearColor);
  framebuffer.clearDepth(scene.raster.clearDepth);
  Pipeline pipeline(framebuffer, {.threads = options.threads, .progress = options.progress});
  for (std::size_t o = 0; o < scene.objects.size(); ++o) submitObject(scene, o, pipeline);
  pipeline.flush();
  if (stats != nullptr) {
    const PipelineStats s = pipeline.stats();
    stats->trianglesIn = s.trianglesIn;
    stats->trianglesDrawn = s.trianglesDrawn;
    stats->fragmentsShaded = s.fragmentsShaded;
  }
  return framebuffer.toImage();
}

}  // namespace lightlab::raster
