// GLSL generation for the GPU renderer: a ShaderKey (everything about an object's state that
// changes code — variant, shading model, light count, light-model switches, colour material,
// texturing) in, vertex and fragment shader source out, for desktop GL 3.3 core or GLSL ES 3.00.
// Values (lights, materials, matrices) are uniforms; the lighting equation is generated once
// (lightingFunctions) and placed in whichever stage lights: vertex (flat, interpolated, Gouraud)
// or fragment (Phong). It is lighting/shade.cpp line for line, in the same operation order.
#pragma once

#include <bit>
#include <cstdint>
#include <string>
#include <tuple>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/scene/scene.h"

namespace lightlab::gpu {

enum class GlslDialect {
  Gl330Core,  ///< `#version 330 core`: desktop OpenGL 3.3 core profile and later
  Es300,      ///< `#version 300 es`: OpenGL ES 3.0 / WebGL 2
};

/// Everything that changes the generated code. Two objects with equal keys share one program.
struct ShaderKey {
  LightingVariant variant = LightingVariant::OpenGL;
  Shading shading = Shading::Gouraud;
  int lightCount = 0;  ///< enabled lights: the size of the `lights[]` uniform array, ≥ 0
  bool localViewer = false;
  bool twoSide = false;
  bool separateSpecular = false;
  /// enabled == false makes face and mode irrelevant (makeShaderKey then resets them to the
  /// defaults, so they do not split the cache).
  ColorMaterial colorMaterial;
  bool texture = false;  ///< texturing on; texEnv matters only then (reset to Modulate if off)
  TexEnvMode texEnv = TexEnvMode::Modulate;
  /// GL_NORMALIZE. GL_RESCALE_NORMAL is a uniform factor (1 when off), not code.
  bool normalize = true;
  /// Shadow maps: bit e set when enabled light e (the e-th of lights[]) casts them; its maps are
  /// the k-th sampler (k: the set bits below e) and the k-th ShadowLight of block Shadows.
  /// 0: no shadows, the code of the local model alone.
  std::uint64_t shadowLights = 0;
  bool shadowScalesAmbient = false;  ///< the visibility scales the lights' ambient terms too

  /// The lights with shadow maps (set bits of shadowLights).
  int shadowCount() const { return std::popcount(shadowLights); }

  bool operator==(const ShaderKey&) const = default;
  /// A strict order, so that keys can index a std::map.
  bool operator<(const ShaderKey& o) const { return tie() < o.tie(); }

 private:
  std::tuple<int, int, int, bool, bool, bool, bool, int, int, bool, int, bool, std::uint64_t, bool>
  tie() const {
    return {int(variant),
            int(shading),
            lightCount,
            localViewer,
            twoSide,
            separateSpecular,
            colorMaterial.enabled,
            int(colorMaterial.face),
            int(colorMaterial.mode),
            texture,
            int(texEnv),
            normalize,
            shadowLights,
            shadowScalesAmbient};
  }
};

/// The key for drawing `object` of `scene` (lights from scene.lighting, colour material and
/// texture from the object, shading and normalize from the scene, shadow maps from the scene's
/// shadows: shadowMapLights).
ShaderKey makeShaderKey(const Scene& scene, const Object& object);

/// Bit e set when enabled light e of `scene` casts shadow maps: its shadow mode (its own, else
/// the scene's) is "map" (render/shadows.cpp's rule). Lights past the 64th enabled one cannot.
std::uint64_t shadowMapLights(const Scene& scene);

/// A short readable name of a key, e.g. "gouraud opengl 3 lights two-side tex:modulate" (for
/// error messages and test output).
std::string describe(const ShaderKey& key);

struct ShaderSource {
  std::string vertex;
  std::string fragment;
};

/// The renderer's program for `key`. Vertex inputs: location 0 position, 1 normal, 2 colour
/// (RGBA), 3 texture coordinates (object space). Uniforms: mat4 viewFromObject, mat4
/// clipFromView, mat3 normalMatrix (transpose(inverse(upper 3×3 of viewFromObject))), float
/// normalScale (GL_RESCALE_NORMAL's f, else 1), sampler2D tex (unit 0, when textured). Blocks
/// (std140, uniforms.h): `Lights` (when lightCount > 0), `Materials`, `LightModel`. Fragment
/// output: location 0, the colour sum primary + secondary (GL 2.1 §3.9).
/// With shadow maps (key.shadowLights): block `Shadows` (std140, uniforms.h), sampler2DArray
/// shadowMap0…shadowMap{n−1} (depth textures, a layer per view, units kShadowUnit + k). Phong
/// looks each light's visibility up per fragment and multiplies its terms
/// (shadowVisibility); the per-vertex models light their vertices per light (shares, varyings)
/// and combine them per fragment with the visibility, as lighting/shade.h's combineShares.
ShaderSource generateShaders(const ShaderKey& key, GlslDialect dialect);

/// The vec4 varyings the per-vertex models' shares pass from vertex to fragment stage under
/// shadow maps (the eye position, each side's base and shares packed four floats a vector, the
/// texture coordinates); 0 for a key without shares (Phong, or no shadow maps). The renderer
/// checks it against the context's limits (GL_MAX_VARYING_COMPONENTS / 4: at least 15).
int shareVaryingVectors(const ShaderKey& key);

/// The GLSL lighting code alone (no #version): the std140 blocks, helpers, and
/// `SideColors shadeFront(vec3 pEye, vec3 nEye, vec4 color)` — plus shadeBack, lit with −n and
/// the back material, when key.twoSide. Every generated program includes exactly this text.
std::string lightingFunctions(const ShaderKey& key);

/// A vertex-only probe of the lighting code for tests: inputs location 0 pEye, 1 nEye, 2 colour
/// (and for a Phong key with shadow maps, 3: the visibility of its first four lights with maps,
/// the others 1); outputs (captured with transform feedback, in this order) vec4 frontPrimary,
/// frontSecondary, backPrimary, backSecondary — what shade() returns. The fragment shader is a stub
/// the linker needs.
ShaderSource generateLightingProbe(const ShaderKey& key, GlslDialect dialect);

/// The transform-feedback varyings of generateLightingProbe, in capture order.
inline constexpr const char* kProbeVaryings[] = {"frontPrimary", "frontSecondary", "backPrimary",
                                                 "backSecondary"};

/// A vertex-only probe of the shares code (key.shadowLights ≠ 0; any shading) for tests: inputs
/// as generateLightingProbe's; outputs (kSharesProbeVaryings, in this order) the front side's
/// vec4 sharesBase (RGB: the base plus the shares of the lights without maps; A: the clamped
/// diffuse alpha), vec3 sharesBaseSecondary (their secondary shares) and, for the first four
/// lights with maps, vec3 sharesLight0…3 and sharesSecondary0…3 (zero past the last).
ShaderSource generateSharesProbe(const ShaderKey& key, GlslDialect dialect);
inline constexpr const char* kSharesProbeVaryings[] = {
    "sharesBase",   "sharesBaseSecondary", "sharesLight0", "sharesSecondary0",
    "sharesLight1", "sharesSecondary1",    "sharesLight2", "sharesSecondary2",
    "sharesLight3", "sharesSecondary3"};

}  // namespace lightlab::gpu
