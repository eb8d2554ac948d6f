// Steady state allocates nothing: its own binary, because it replaces the global operator new
// (tests/support/alloc_counter.h).
#include <gtest/gtest.h>

#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

#include "alloc_counter.h"
#include "lightlab/raster/raster.h"
#include "lightlab/raster/test_shapes.h"

namespace lightlab::raster {
namespace {

Scene sphereScene(Shading shading, int size) {
  Scene s;
  s.width = s.height = size;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  s.shading = shading;
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(glm::vec4(1, 1, 1, 0));
  s.lighting.lights[1].setEnabled(true);
  s.lighting.lights[1].setPosition(glm::vec4(-2, 0, 1, 1));
  Object o;
  o.mesh = testing::uvSphere(1.0f, 96, 48);  // 9,000 triangles: the parallel setup paths
  o.front.setSpecular(glm::vec4(0.8f));
  o.front.setShininess(24.0f);
  s.objects.push_back(o);
  o.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, -1));
  o.mesh = testing::uvSphere(1.0f, 8, 4);  // a small draw between large ones
  s.objects.push_back(o);
  s.objects.push_back(s.objects[0]);
  return s;
}

// A renderer drawing the same scene again allocates nothing: buffers, workers and scratch persist
// (large objects take the parallel setup and binning paths; several shading models).
TEST(Raster, RenderingAgainAllocatesNothing) {
  for (Shading shading : {Shading::Gouraud, Shading::Flat, Shading::Phong, Shading::Interpolated}) {
    const Scene s = sphereScene(shading, 200);
    Renderer renderer({.threads = 2, .progress = {}});
    renderer.render(s);
    renderer.render(s);
    const std::uint64_t before = testing::allocationCount();
    RenderStats stats;
    renderer.render(s, &stats);
    EXPECT_EQ(testing::allocationCount() - before, 0u) << int(shading);
    EXPECT_GT(stats.fragmentsShaded, 10000u);
  }
}

}  // namespace
}  // namespace lightlab::raster
