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
#include "lightlab/raster/texture.h"
#include "lightlab/render/render.h"
#include "osmesa_context.h"

namespace lightlab {
namespace {

using testing::glFace;
using testing::glMode;
using testing::setMaterial;

// The same scene through OpenGL 1.x calls, as a student's program would draw it.
Image renderWithMesa(const Scene& s) {
  testing::OsMesaContext context(s.width, s.height);
  testing::setFrame(s);
  testing::setLighting(s.lighting);
  glEnable(GL_LIGHTING);
  glShadeModel(s.shading == Shading::Flat ? GL_FLAT : GL_SMOOTH);
  std::vector<GLuint> textures(s.objects.size(), 0);
  glGenTextures(GLsizei(textures.size()), textures.data());
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    const Object& o = s.objects[oi];
    if (o.texture) {
      const Texture& t = *o.texture;
      glBindTexture(GL_TEXTURE_2D, textures[oi]);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   t.texels.data());
      const GLint filter = GLint(glOf(kTextureFilterNames, t.filter));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
      auto wrap = [](TextureWrap w) { return GLint(glOf(kTextureWrapNames, w)); };
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap(t.wrapS));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap(t.wrapT));
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(glOf(kTexEnvNames, o.texEnv)));
      glEnable(GL_TEXTURE_2D);
    } else {
      glDisable(GL_TEXTURE_2D);
    }
    glDisable(GL_COLOR_MATERIAL);
    setMaterial(GL_FRONT, o.front);
    setMaterial(GL_BACK, o.back);
    glColorMaterial(glFace(o.colorMaterial.face), glMode(o.colorMaterial.mode));
    if (o.colorMaterial.enabled) glEnable(GL_COLOR_MATERIAL);
    glLoadMatrixf(glm::value_ptr(s.camera.viewFromWorld * o.worldFromObject));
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
