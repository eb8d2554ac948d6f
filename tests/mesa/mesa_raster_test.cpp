// Image differential tests of the CPU rasterizer against Mesa's fixed-function pipeline: each
// scene (tests/scenes: rasterScenes(), shared with gpu_test) is drawn by lightlab::raster::render
// and, through the OpenGL 1.x API, by OSMesa (llvmpipe); the images must agree in coverage and
// colour (tolerances below).
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "differential_scenes.h"
#include "gl_state.h"
#include "image_match.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "lightlab/raster/texture.h"
#include "osmesa_context.h"

namespace lightlab {
namespace {

// The same scene through OpenGL 1.x calls, as a student's program would draw it.
Image renderWithMesa(const Scene& s) {
  testing::OsMesaContext context(s.width, s.height);
  testing::setFixedFunction(s);
  std::vector<GLuint> textures(s.objects.size(), 0);
  glGenTextures(GLsizei(textures.size()), textures.data());
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    const Object& o = s.objects[oi];
    if (o.texture) {
      glBindTexture(GL_TEXTURE_2D, textures[oi]);
      testing::setTextureImage(*o.texture);
      testing::enableTexturing(o.texEnv);
    } else {
      glDisable(GL_TEXTURE_2D);
    }
    testing::setObjectMaterials(o);
    testing::loadModelview(s, o);
    const Mesh& m = *o.mesh;
    glBegin(GL_TRIANGLES);
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::vec3 face =
          glm::normalize(glm::cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                    m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]));
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = m.indices[t + std::size_t(k)];
        glColor4fv(glm::value_ptr(m.colors.empty() ? o.color : m.colors[i]));
        if (!m.texcoords.empty()) glTexCoord2fv(glm::value_ptr(m.texcoords[i]));
        glNormal3fv(glm::value_ptr(s.shading == Shading::Interpolated ? face : m.normals[i]));
        glVertex3fv(glm::value_ptr(m.positions[i]));
      }
    }
    glEnd();
  }
  glFinish();
  return Image::fromBottomUp(context.pixels().data(), s.width, s.height);
}

using testing::NamedScene;

class MesaRaster : public ::testing::TestWithParam<NamedScene> {};

TEST_P(MesaRaster, MatchesMesa) {
  const Scene s = GetParam().make();
  const Image ours = raster::render(s);
  const Image mesa = renderWithMesa(s);
  testing::expectImagesMatch(GetParam().name, ours, mesa, 1, 0.999);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MesaRaster, ::testing::ValuesIn(testing::rasterScenes()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace lightlab
