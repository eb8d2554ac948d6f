// The lecture's shading models (DESIGN.md §1.7) as every backend takes them: which normal the
// vertex stage lights with and whether colour or the normal is interpolated. In: nothing.
// Out: the enum; its names are fixed/names.h's kShadingNames.
#pragma once

namespace lightlab {

/// The lecture's shading models (DESIGN.md §1.7).
enum class Shading {
  Flat,          ///< one colour per triangle: its provoking (last) vertex's lit colour (OpenGL)
  Interpolated,  ///< per-vertex lighting with the triangle's own face normal, colour interpolated
  Gouraud,       ///< per-vertex lighting with the mesh's vertex normals, colour interpolated
  Phong,         ///< normal and eye position interpolated, renormalized, lit per pixel
};

}  // namespace lightlab
