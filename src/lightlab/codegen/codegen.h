// The OpenGL C code generator: a Scene in, C text out — the OpenGL 1.x lighting calls that
// produce the picture (glLightModel, glLightfv, glMaterialfv, glColorMaterial, glShadeModel, each
// light position where it stands relative to gluLookAt and the model transforms), and a whole C99
// program that draws the scene through OSMesa and writes a PNG. What OpenGL 1.x cannot draw
// (Phong shading, the textbook equation) is drawn as the nearest thing it can, and said so.
#pragma once

#include <string>
#include <vector>

#include "lightlab/scene/scene.h"

namespace lightlab::codegen {

struct CallOptions {
  /// Every parameter of every enabled light, material and light model, not only those that
  /// differ from OpenGL's defaults (and, for materials, from the previous object's).
  bool allParameters = false;
  /// The camera as gluPerspective / gluLookAt (the lecture's calls; GLU computes in double, so
  /// matrices may differ from the renderer's in the last bit). false: glLoadMatrixf /
  /// glMultMatrixf of exactly the renderer's float matrices, the GLU call as a comment.
  bool glu = true;
};

struct ProgramOptions {
  CallOptions calls;
};

/// What OpenGL 1.x cannot draw as `scene` asks and what the generated code draws instead, one
/// sentence each ("Phong shading: OpenGL 1.x has none; drawn with Gouraud shading."). Empty when
/// the generated code draws exactly what raster::render draws.
std::vector<std::string> substitutions(const Scene& scene);

/// The scene with every substitution applied: what the generated code draws (shading Phong →
/// Gouraud, variant Textbook → OpenGL, lights past GL_LIGHT7 disabled). Render it to compare.
Scene representable(const Scene& scene);

/// The lighting calls as C statements, lightly commented: glShadeModel, glLightModel*,
/// glEnable(GL_LIGHTING), each enabled light's parameters (those differing from GL_LIGHTi's
/// defaults) and glEnable(GL_LIGHTi), the modelview with the light positions where their
/// placements (Scene::lightPlacements) put them — before the view transform (eye space), after it
/// (world), after an object's model transform (object) — and per object its glMaterialfv and
/// glColorMaterial calls. The GLfloat arrays come first, so the text is a valid C89 block body
/// (with <GL/gl.h> and, when options.glu, <GL/glu.h>). Throws std::invalid_argument when a light
/// placement names no object of the scene.
std::string lightingCalls(const Scene& scene, const CallOptions& options = {});

/// A complete C99 program that draws `scene` with OSMesa (OSMesaCreateContextExt(OSMESA_RGBA,
/// 24, 0, 0, NULL)) and OpenGL 1.x calls only, and writes the picture to the PNG named by
/// argv[1] (stb_image_write). Meshes are static vertex arrays drawn with glDrawElements
/// (glDrawArrays of per-corner face normals for Interpolated shading); textures are embedded
/// texel arrays. Build: cc -std=c99 prog.c $(pkg-config --cflags --libs osmesa glu) -lm.
/// A comment at the top lists substitutions(scene). Throws std::invalid_argument as
/// lightingCalls does, or for a mesh whose indices or attributes are inconsistent.
std::string cProgram(const Scene& scene, const ProgramOptions& options = {});

/// A float as a C constant that reads back as the same float: the shortest decimal that
/// round-trips, with a decimal point and an `f` suffix ("0.4f", "1.0f", "1e-05f", "-0.0f").
/// Throws std::invalid_argument for NaN and infinity (C89 has no constant for them).
std::string cFloat(float value);

}  // namespace lightlab::codegen
