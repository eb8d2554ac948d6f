// The Mesa llvmpipe side of lightlab-bench: a Scene drawn through OSMesa as an OpenGL program
// would draw it — meshes uploaded once into VBOs, then per frame glClear, one glDrawElements per
// object and glFinish. Flat and Gouraud use the fixed-function pipeline; Phong a GLSL program
// with the light count compiled in, evaluating lightlab's per-fragment equation.
#pragma once

#include <memory>
#include <string>

#include "lightlab/image/image.h"
#include "lightlab/scene/scene.h"

namespace lightlab::bench {

class MesaRenderer {
 public:
  /// Creates the OSMesa context (scene.width × scene.height), the GL state, the buffers and for
  /// Phong the program. llvmpipe reads LP_NUM_THREADS here, the first time in a process. Throws
  /// std::runtime_error for what it cannot draw (Interpolated shading, more than 8 lights
  /// without Phong, colour material under Phong) or a GL failure.
  explicit MesaRenderer(const Scene& scene);
  ~MesaRenderer();
  MesaRenderer(const MesaRenderer&) = delete;
  MesaRenderer& operator=(const MesaRenderer&) = delete;

  /// One frame: clear, every object, glFinish.
  void renderFrame();
  /// The last frame (top row first).
  Image image() const;
  /// glGetString(GL_RENDERER), glGetString(GL_VERSION).
  std::string rendererString() const;
  std::string versionString() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightlab::bench
