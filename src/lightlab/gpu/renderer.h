// The GPU renderer: draws a Scene with OpenGL 3.3 core (or OpenGL ES 3.0) using GLSL generated
// for each object's lighting state (glsl.h), the same equation as the CPU renderer. In: a Scene
// and a current GL context (headless, context.h, or a caller's window). Out: pixels in the
// bound framebuffer (draw) or an RGBA8 Image read back from the renderer's own FBO (render).
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "lightlab/gpu/glsl.h"
#include "lightlab/image/image.h"
#include "lightlab/scene/scene.h"

namespace lightlab::gpu {

/// A shader that failed to compile or link: what() holds the driver's info log, the key, and
/// the offending source line(s) when the log names one.
class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Renderer {
 public:
  /// Needs a current context of the matching API (GL 3.3 core for Gl330Core, ES 3.0 for
  /// Es300) and uses it for its whole life: every call, the destructor included, must run with
  /// that context current. Throws std::runtime_error if the context is older.
  explicit Renderer(GlslDialect dialect = GlslDialect::Gl330Core);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` into the currently bound draw framebuffer, in the scene.width ×
  /// scene.height rectangle whose lower-left corner is (viewportX, viewportY) in window
  /// pixels: clears that rectangle only (scissored) to the clear colour and clear depth, then
  /// draws every object with the scene's depth test, depth function, depth range, culling and
  /// front face. The framebuffer needs a depth buffer for the depth test to mean anything.
  /// With shadow maps (Scene::shadows, lightShadows: mode "map") it first draws the lights'
  /// maps that changed into depth textures of its own (kept for the next call), then looks
  /// them up as the CPU renderer does (docs/gpu.md, "Shadow maps"); std::invalid_argument when
  /// the context cannot sample that many maps or pass the shares' varyings.
  /// Restores the state it changes (see docs/gpu.md for the list) except the generic vertex
  /// attribute values 2 and 3. Throws std::invalid_argument for a bad scene (as
  /// raster::render), ShaderError for a shader the driver rejects.
  void draw(const Scene& scene, int viewportX = 0, int viewportY = 0);

  /// Draws into the renderer's own framebuffer (RGBA8 + 24-bit depth, kept for the next call of
  /// the same size) and reads it back, top row first like raster::render. Throws
  /// std::invalid_argument when a size exceeds [1, 16384] or what the context supports
  /// (GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS).
  Image render(const Scene& scene);

  GlslDialect dialect() const { return dialect_; }
  /// Cache sizes, for tests: programs (one per ShaderKey), uploaded meshes (per Mesh pointer
  /// and whether it is expanded for interpolated shading), textures (per Texture pointer).
  std::size_t programCount() const;
  std::size_t meshCount() const;
  std::size_t textureCount() const;
  /// Shadow-map views (a light's map, cascades, cube faces) the last draw drew, and kept from
  /// the draw before because nothing they depend on changed (for tests).
  std::size_t shadowViewsDrawn() const;
  std::size_t shadowViewsKept() const;

 private:
  void drawValidated(const Scene& scene, int viewportX, int viewportY);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GlslDialect dialect_;
};

/// Compiles and links a program from `source` in the current context, for the renderer and
/// tests. `feedbackVaryings` (may be null) are captured interleaved by transform feedback.
/// Binds the blocks Lights, Materials and LightModel, where present, to kLightsBinding,
/// kMaterialsBinding and kLightModelBinding (uniforms.h). Throws ShaderError naming `what`, the
/// info log and the offending source line(s).
unsigned compileProgram(const ShaderSource& source, const std::string& what,
                        const char* const* feedbackVaryings = nullptr, int feedbackCount = 0);

}  // namespace lightlab::gpu
