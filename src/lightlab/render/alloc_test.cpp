// Steady state allocates nothing: its own binary, because it replaces the global operator new
// (tests/support/alloc_counter.h).
#include <gtest/gtest.h>

#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

#include "alloc_counter.h"
#include "lightlab/render/render.h"
#include "lightlab/render/test_shapes.h"

namespace lightlab::raster {
namespace {

// Two large spheres (9,000 triangles each: the parallel setup paths) with a small one between.
Scene threeSpheres(Shading shading) {
  Scene s = testing::sphereScene(shading, 200);
  s.objects[0].mesh = testing::uvSphere(1.0f, 96, 48);
  Object small = s.objects[0];
  small.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, -1));
  small.mesh = testing::uvSphere(1.0f, 8, 4);
  s.objects.push_back(small);
  s.objects.push_back(s.objects[0]);
  return s;
}

// A renderer drawing the same scene again allocates nothing: buffers, workers and scratch persist
// (large objects take the parallel setup and binning paths; several shading models).
TEST(Raster, RenderingAgainAllocatesNothing) {
  for (Shading shading : {Shading::Gouraud, Shading::Flat, Shading::Phong, Shading::Interpolated}) {
    const Scene s = threeSpheres(shading);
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
