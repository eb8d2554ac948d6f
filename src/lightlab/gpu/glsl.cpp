#include "lightlab/gpu/glsl.h"

#include <string_view>

#include <fmt/format.h>

#include "lightlab/fixed/names.h"

namespace lightlab::gpu {
namespace {

const char* header(GlslDialect dialect) {
  // GLSL ES has no default float precision in the fragment stage; highp everywhere keeps both
  // stages in IEEE single precision, as shade() computes.
  return dialect == GlslDialect::Es300
             ? "#version 300 es\nprecision highp float;\nprecision highp int;\n"
             : "#version 330 core\n";
}

std::string_view name(Shading s) {
  return nameOf(kShadingNames, s);
}

std::string_view name(TexEnvMode m) {
  return nameOf(kTexEnvNames, m);
}

const char* name(ColorMaterialMode m) {
  switch (m) {
    case ColorMaterialMode::Emission:
      return "emission";
    case ColorMaterialMode::Ambient:
      return "ambient";
    case ColorMaterialMode::Diffuse:
      return "diffuse";
    case ColorMaterialMode::Specular:
      return "specular";
    case ColorMaterialMode::AmbientAndDiffuse:
      return "ambient-and-diffuse";
  }
  return "?";
}

// GL_COLOR_MATERIAL (GL 2.1 §2.14.3) on one side, as effectiveMaterial() in shade.cpp: the
// vertex colour replaces the tracked parameter(s) before the equation runs.
std::string colorMaterialCode(const ShaderKey& key, Face side) {
  const ColorMaterial& cm = key.colorMaterial;
  if (!cm.enabled || !(cm.face == Face::FrontAndBack || cm.face == side)) return "";
  switch (cm.mode) {
    case ColorMaterialMode::Emission:
      return "  m.emission = color;\n";
    case ColorMaterialMode::Ambient:
      return "  m.ambient = color;\n";
    case ColorMaterialMode::Diffuse:
      return "  m.diffuse = color;\n";
    case ColorMaterialMode::Specular:
      return "  m.specular = color;\n";
    case ColorMaterialMode::AmbientAndDiffuse:
      return "  m.ambient = color;\n  m.diffuse = color;\n";
  }
  return "";
}

// The texture function of an RGBA texture (GL 2.1 table 3.22), as raster/texture.cpp.
const char* texEnvCode(TexEnvMode mode) {
  switch (mode) {
    case TexEnvMode::Modulate:
      return "  primary = primary * texel;\n";
    case TexEnvMode::Replace:
      return "  primary = texel;\n";
    case TexEnvMode::Decal:
      return "  primary = vec4(primary.rgb * (1.0 - texel.a) + texel.rgb * texel.a, "
             "primary.a);\n";
    case TexEnvMode::Blend:  // liblightlab-gl's only: no scene has them
    case TexEnvMode::Add:
      break;
  }
  return "";
}

// The fragment stage's end, shared by every shading model: texture environment on the primary
// colour, then the colour sum (GL 2.1 §3.9) — which keeps highlights white over a texture.
std::string colorSumCode(const ShaderKey& key) {
  std::string s;
  if (key.texture) {
    s += "  vec4 texel = texture(tex, vTexcoord);\n";
    s += texEnvCode(key.texEnv);
  }
  s += "  fragColor = primary + vec4(secondary.rgb, 0.0);\n";
  return s;
}

// Vertex inputs, matrices and the eye-space normal (GL 2.1 §2.11.3, lighting/normals.cpp:
// M⁻ᵀ·n, times the rescale factor, then normalized with a zero normal kept zero).
std::string vertexPrelude(const ShaderKey& key) {
  std::string s =
      "layout(location = 0) in vec3 position;\n"
      "layout(location = 1) in vec3 normal;\n"
      "layout(location = 2) in vec4 color;\n"
      "layout(location = 3) in vec2 texcoord;\n"
      "uniform mat4 viewFromObject;\n"
      "uniform mat4 clipFromView;\n"
      "uniform mat3 normalMatrix;\n"
      "uniform float normalScale;\n"
      "vec3 eyeNormal(vec3 nObject) {\n"
      "  vec3 n = normalMatrix * nObject * normalScale;\n";
  if (key.normalize) {
    s += "  float len = length(n);\n  if (len > 0.0) n /= len;\n";
  }
  s += "  return n;\n}\n";
  return s;
}

// The std140 blocks (Lights, Materials, LightModel; uniforms.h mirrors them byte for byte) and
// the helpers the lighting code calls (clamp01, safeNormalize, powLimit).
std::string uniformBlocks(const ShaderKey& key) {
  std::string s;
  s += "struct Light {\n"
       "  vec4 ambient;\n"
       "  vec4 diffuse;\n"
       "  vec4 specular;\n"
       "  vec4 position;       // eye space; w == 0: directional\n"
       "  vec4 spotDirection;  // xyz; w = spot exponent\n"
       "  vec4 attenuation;    // k0, k1, k2, cos(spot cutoff)\n"
       "  int spot;            // 1: a spot light (cutoff != 180)\n"
       "};\n"
       "struct Material {\n"
       "  vec4 ambient;\n"
       "  vec4 diffuse;\n"
       "  vec4 specular;\n"
       "  vec4 emission;\n"
       "  float shininess;\n"
       "};\n";
  if (key.lightCount > 0) {
    s +=
        fmt::format("layout(std140) uniform Lights {{\n  Light lights[{}];\n}};\n", key.lightCount);
  }
  s += "layout(std140) uniform Materials {\n"
       "  Material frontMaterial;\n"
       "  Material backMaterial;\n"
       "};\n"
       "layout(std140) uniform LightModel {\n"
       "  vec4 lightModelAmbient;\n"
       "};\n"
       "struct SideColors {\n"
       "  vec4 primary;\n"
       "  vec4 secondary;\n"
       "};\n"
       // NaN fails both comparisons and becomes 0, as clamp01 in shade.cpp.
       "float clamp01(float v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }\n"
       "vec3 clamp01(vec3 v) { return vec3(clamp01(v.x), clamp01(v.y), clamp01(v.z)); }\n"
       "vec3 safeNormalize(vec3 v) {\n"
       "  float len = length(v);\n"
       "  return len > 0.0 ? v / len : vec3(0.0);\n"
       "}\n"
       // std::pow's limits: x^0 = 1 (also 0^0), 0^e = 0; GLSL leaves pow(x <= 0, e) undefined.
       "float powLimit(float x, float e) {\n"
       "  if (e == 0.0) return 1.0;\n"
       "  return x > 0.0 ? pow(x, e) : 0.0;\n"
       "}\n";
  return s;
}

// What the light loop does with a light's terms: adds them (the local model), adds them times the
// light's visibility (Phong with shadow maps), or keeps them apart per light (shares).
enum class LoopTerms { Sum, Visibility, Shares };

// Phong with shadow maps multiplies by visibility; the per-vertex models under shadow maps light
// shares instead (lightShares), and their lightSide is the local model's.
LoopTerms loopTermsOf(const ShaderKey& key) {
  return key.shadowLights != 0 && key.shading == Shading::Phong ? LoopTerms::Visibility
                                                                : LoopTerms::Sum;
}

// The loop over the key.lightCount (> 0) enabled lights inside lightSide() (or lightShares()):
// one light's contribution added to `primary` and `secondary`, as evaluateLight of shade.cpp.
std::string lightLoop(const ShaderKey& key, LoopTerms terms) {
  const bool textbook = key.variant == LightingVariant::Textbook;
  std::string s;
  s += fmt::format("  for (int i = 0; i < {}; ++i) {{\n", key.lightCount);
  s += "    vec4 lp = lights[i].position;\n"
       "    vec3 vp;\n"
       "    float att = 1.0;\n"
       "    if (lp.w == 0.0) {\n"
       "      vp = safeNormalize(lp.xyz);\n"
       "    } else {\n"
       "      vec3 toLight = lp.xyz / lp.w - p;\n"
       "      float d = length(toLight);\n"
       "      vp = d > 0.0 ? toLight / d : vec3(0.0);\n"
       "      vec4 k = lights[i].attenuation;\n"
       "      att = 1.0 / (k.x + k.y * d + k.z * d * d);\n";
  if (textbook) s += "      att = min(att, 1.0);  // the lecture's min(1/(...), 1)\n";
  s += "    }\n"
       "    float spot = 1.0;\n"
       "    if (lights[i].spot != 0) {  // directional lights too (GL 2.1 §2.14.1)\n"
       "      float cosAngle = dot(-vp, safeNormalize(lights[i].spotDirection.xyz));\n"
       "      spot = cosAngle >= lights[i].attenuation.w\n"
       "                 ? powLimit(max(cosAngle, 0.0), lights[i].spotDirection.w)\n"
       "                 : 0.0;\n"
       "    }\n"
       "    float nDotL = max(dot(n, vp), 0.0);\n";
  s += key.localViewer ? "    vec3 toEye = safeNormalize(-p);\n"
                       : "    vec3 toEye = vec3(0.0, 0.0, 1.0);\n";
  if (textbook) {
    s += "    vec3 r = 2.0 * dot(n, vp) * n - vp;  // Phong's reflection vector\n"
         "    float specularDot = max(dot(r, toEye), 0.0);\n";
  } else {
    s += "    float specularDot = max(dot(n, safeNormalize(vp + toEye)), 0.0);  // Blinn\n";
  }
  s += "    float f = nDotL != 0.0 ? powLimit(specularDot, m.shininess) : 0.0;\n"
       "    float scale = att * spot;\n"
       "    if (scale == 0.0) continue;  // nothing, not even 0 * inf\n";
  if (terms == LoopTerms::Shares) {
    // shadeShares (shade.cpp's SharesKernel): the light's terms kept apart, unclamped. A light
    // without a map (visibility 1) goes into the base: it needs no varyings of its own.
    s += "    vec3 ambientTerm = scale * (m.ambient.rgb * lights[i].ambient.rgb);\n"
         "    vec3 diffuseTerm = scale * nDotL * (m.diffuse.rgb * lights[i].diffuse.rgb);\n"
         "    vec3 specularTerm = scale * f * (m.specular.rgb * lights[i].specular.rgb);\n";
    s += key.shadowScalesAmbient ? "    vec3 share = ambientTerm + diffuseTerm;\n"
                                 : "    primary += ambientTerm;\n    vec3 share = diffuseTerm;\n";
    if (!key.separateSpecular) s += "    share = share + specularTerm;\n";
    s += "    int k = kShadowSlot[i];\n"
         "    if (k < 0) {\n"
         "      unshadowed += share;\n";
    if (key.separateSpecular) s += "      secondary += specularTerm;\n";
    s += "    } else {\n"
         "      shareLight[k] = share;\n";
    if (key.separateSpecular) s += "      shareSecondary[k] = specularTerm;\n";
    s += "    }\n  }\n";
    return s;
  }
  if (terms == LoopTerms::Visibility) {
    // The light's visibility (shadow maps) multiplies its diffuse and specular terms, and its
    // ambient term under scalesAmbient: shade.cpp's VisibilityIn::apply, v · term.
    s += "    float v = lightVisibility[i];\n";
    s += key.shadowScalesAmbient
             ? "    primary += v * (scale * (m.ambient.rgb * lights[i].ambient.rgb));\n"
             : "    primary += scale * (m.ambient.rgb * lights[i].ambient.rgb);\n";
    s += "    primary += v * (scale * nDotL * (m.diffuse.rgb * lights[i].diffuse.rgb));\n";
    s += key.separateSpecular
             ? "    secondary += v * (scale * f * (m.specular.rgb * lights[i].specular.rgb));\n"
             : "    primary += v * (scale * f * (m.specular.rgb * lights[i].specular.rgb));\n";
    s += "  }\n";
    return s;
  }
  s += "    primary += scale * (m.ambient.rgb * lights[i].ambient.rgb);\n"
       "    primary += scale * nDotL * (m.diffuse.rgb * lights[i].diffuse.rgb);\n";
  s += key.separateSpecular
           ? "    secondary += scale * f * (m.specular.rgb * lights[i].specular.rgb);\n"
           : "    primary += scale * f * (m.specular.rgb * lights[i].specular.rgb);\n";
  s += "  }\n";
  return s;
}

// `SideColors lightSide(Material m, vec3 p, vec3 n)`: one side lit (evaluateSide of shade.cpp).
std::string lightSideFunction(const ShaderKey& key) {
  std::string s;
  s += "SideColors lightSide(Material m, vec3 p, vec3 n) {\n"
       "  vec3 primary = m.emission.rgb + m.ambient.rgb * lightModelAmbient.rgb;\n"
       "  vec3 secondary = vec3(0.0);\n";
  if (key.lightCount > 0) s += lightLoop(key, loopTermsOf(key));
  s += "  SideColors c;\n"
       "  c.primary = vec4(clamp01(primary), clamp01(m.diffuse.a));\n";
  s += key.separateSpecular ? "  c.secondary = vec4(clamp01(secondary), 0.0);\n"
                            : "  c.secondary = vec4(0.0);\n";
  s += "  return c;\n}\n";
  return s;
}

// shadeFront (and with two-sided lighting shadeBack): a side's material, colour material applied,
// lit by lightSide().
std::string shadeFunctions(const ShaderKey& key) {
  std::string s;
  s += "SideColors shadeFront(vec3 pEye, vec3 nEye, vec4 color) {\n"
       "  Material m = frontMaterial;\n";
  s += colorMaterialCode(key, Face::Front);
  s += "  return lightSide(m, pEye, nEye);\n}\n";
  if (key.twoSide) {
    s += "SideColors shadeBack(vec3 pEye, vec3 nEye, vec4 color) {\n"
         "  Material m = backMaterial;\n";
    s += colorMaterialCode(key, Face::Back);
    s += "  return lightSide(m, pEye, -nEye);\n}\n";
  }
  return s;
}

// The shadow-map lookup (fragment stage): block Shadows (uniforms.h), one sampler2DArray per
// light with maps (a layer per view, window depths), and shadowLookup(), which is
// raster/shadow_map.cpp's shadowVisibility in the operation order of its SIMD kernel
// (shadow_lookup.cpp) for PCF, of its one-point lookup() for PCSS: the view (cascade by eye
// depth, cube face by the major axis in world axes), 1 off the map, the bias along the ray to the
// light, the receiver plane's slope (slope bias, and each tap's depth at its texel's centre).
constexpr const char* kShadowLookup = R"(vec4 shadowToMap(mat4 m, vec3 p, float size) {
  vec4 q = m[0] * p.x + (m[1] * p.y + (m[2] * p.z + m[3]));
  float inv = 1.0 / q.w;
  return vec4((q.x * inv * 0.5 + 0.5) * size, (q.y * inv * 0.5 + 0.5) * size,
              q.z * inv * 0.5 + 0.5, q.w);
}
int shadowViewOf(int l, vec3 p) {
  ivec4 kind = shadowLights[l].kind;
  int k = 0;
  if (kind.w == 1) {  // cascades, nearest first
    for (int c = 0; c + 1 < kind.x; ++c) k += -p.z > shadowLights[l].cascadeEnd[c] ? 1 : 0;
  } else if (kind.w == 2) {  // cube faces +x, -x, +y, -y, +z, -z in world axes
    vec3 q = p - shadowLights[l].light.xyz;
    vec3 d = shadowWorldFromEye[0].xyz * q.x +
             (shadowWorldFromEye[1].xyz * q.y + shadowWorldFromEye[2].xyz * q.z);
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) {
      k = d.x >= 0.0 ? 0 : 1;
    } else if (a.y >= a.z) {
      k = d.y >= 0.0 ? 2 : 3;
    } else {
      k = d.z >= 0.0 ? 4 : 5;
    }
  }
  return k;
}
// The receiver plane's window depth per texel right (x) and up (y); z = 1 where it is seen edge
// on (shadow_map.cpp's planeSlope).
vec3 shadowSlope(mat4 m, vec4 view, float size, bool perspective, vec3 p, vec4 mp, vec3 n) {
  if (!(length(n) > 0.0)) return vec3(0.0, 0.0, 1.0);
  float h = view.w * (perspective ? mp.w : 1.0);
  vec3 t1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  vec3 t2 = cross(n, t1);
  vec4 p1 = shadowToMap(m, p + t1 * h, size);
  vec4 p2 = shadowToMap(m, p + t2 * h, size);
  float j00 = p1.x - mp.x, j01 = p2.x - mp.x, j10 = p1.y - mp.y, j11 = p2.y - mp.y;
  float dz1 = p1.z - mp.z, dz2 = p2.z - mp.z;
  float det = j00 * j11 - j01 * j10;
  if (!(abs(det) > 1e-6) || !(p1.w > 0.0) || !(p2.w > 0.0)) return vec3(0.0, 0.0, 1.0);
  float gx = (dz1 * j11 - dz2 * j10) / det;
  float gy = (dz2 * j00 - dz1 * j01) / det;
  bool edgeOn = isnan(gx) || isinf(gx) || isnan(gy) || isinf(gy);
  return vec3(gx, gy, edgeOn ? 1.0 : 0.0);
}
float shadowDepth(highp sampler2DArray map, int i, int j, int layer, int size) {
  return texelFetch(map, ivec3(clamp(i, 0, size - 1), clamp(j, 0, size - 1), layer), 0).r;
}
// A view's window depth as the light's view depth a (ShadowView::zA, zB).
float shadowDepthOfWindow(vec4 view, bool perspective, float w) {
  float ndc = 2.0 * w - 1.0;
  return perspective ? view.y / (ndc - view.x) : (ndc - view.x) / view.y;
}
// The receiver plane's light depth per texel (perspective 1/a, orthographic a) at the fragment
// and its change per texel right and up; w = 0 where unknown (shadow_map.cpp's receiverSide).
vec4 shadowSide(mat4 m, vec4 view, float size, bool perspective, vec3 p, vec4 mp, vec3 n) {
  if (!(length(n) > 0.0)) return vec4(0.0);
  float h = 16.0 * view.w * (perspective ? mp.w : 1.0);
  vec3 t1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  vec3 t2 = cross(n, t1);
  vec4 p1 = shadowToMap(m, p + t1 * h, size);
  vec4 p2 = shadowToMap(m, p + t2 * h, size);
  if (!(p1.w > 0.0) || !(p2.w > 0.0)) return vec4(0.0);
  float j00 = p1.x - mp.x, j01 = p2.x - mp.x, j10 = p1.y - mp.y, j11 = p2.y - mp.y;
  float det = j00 * j11 - j01 * j10;
  if (!(abs(det) > 1e-6)) return vec4(0.0);
  float f0 = perspective ? 1.0 / mp.w : ((2.0 * mp.z - 1.0) - view.x) / view.y;
  float f1 = perspective ? 1.0 / p1.w : ((2.0 * p1.z - 1.0) - view.x) / view.y;
  float f2 = perspective ? 1.0 / p2.w : ((2.0 * p2.z - 1.0) - view.x) / view.y;
  float d1 = f1 - f0, d2 = f2 - f0;
  float fx = (d1 * j11 - d2 * j10) / det;
  float fy = (d2 * j00 - d1 * j01) / det;
  bool known = !(isnan(fx) || isinf(fx) || isnan(fy) || isinf(fy));
  return vec4(f0, fx, fy, known ? 1.0 : 0.0);
}
// Whether texel (i, j) of depth d hides part of the light from the receiver (shadow_map.cpp's
// occludes): nearer than the receiver plane, within the cone to the light's sphere, on the light's
// side of the receiver's plane.
bool shadowOccludes(int i, int j, float d, vec4 mp, vec4 view, bool perspective, float a,
                    float zRef, float gx, float gy, vec4 side, float front, float coneScale) {
  float receiver = zRef + gx * (float(i) + 0.5 - mp.x) + gy * (float(j) + 0.5 - mp.y);
  if (!(d < receiver)) return false;
  float aq = shadowDepthOfWindow(view, perspective, d);
  float dx = float(i) + 0.5 - mp.x, dy = float(j) + 0.5 - mp.y;
  float cone = perspective ? coneScale * (a - aq) / aq : coneScale * (a - aq);
  if (!(max(abs(dx), abs(dy)) <= cone + 0.5)) return false;
  if (side.w == 0.0) return true;
  float plane = side.x + side.y * dx + side.z * dy;
  return perspective ? aq * plane < front : aq < plane - front;
}
// PCSS (shadow_map.cpp's lookup, one point): the blockers' mean depth over the search region, the
// penumbra's width, PCF over it, times the part of the light's sphere on the receiver's side.
float shadowPcss(highp sampler2DArray map, int layer, int size, vec4 view, bool perspective,
                 mat4 m, vec3 p, vec3 n, vec3 lightEye, vec4 mp, float a,
                 float bias, float zRef, float gx, float gy, float radius, int taps0) {
  float texelWorld = perspective ? view.w * a : view.w;
  vec4 side = shadowSide(m, view, float(size), perspective, p, mp, n);
  float margin = bias + texelWorld;
  float front = perspective ? max(1.0 - margin / max(length(p - lightEye), margin), 0.0) : margin;
  float coneScale = perspective ? radius / (a * view.w) : radius / view.w;
  float search = perspective ? radius * (a - view.z) / (a * view.z * view.w)
                             : radius * (a - view.z) / view.w;
  search = clamp(search, 1.0, 128.0);
  float step = 2.0 * search / 5.0;
  float blockerSum = 0.0;
  int blockers = 0;
  for (int b = 0; b < 6; ++b) {
    int j = int(floor(mp.y - search + step * float(b)));
    for (int c = 0; c < 6; ++c) {
      int i = int(floor(mp.x - search + step * float(c)));
      float d = shadowDepth(map, i, j, layer, size);
      if (shadowOccludes(i, j, d, mp, view, perspective, a, zRef, gx, gy, side, front,
                         coneScale)) {
        blockerSum += shadowDepthOfWindow(view, perspective, d);
        ++blockers;
      }
    }
  }
  float horizon = 1.0;
  if (perspective && length(n) > 0.0) {
    float s = abs(dot(n, lightEye - p));
    horizon = min(1.0, (radius + s) / (2.0 * radius));
  }
  if (blockers == 0) return horizon;
  float aBlocker = blockerSum / float(blockers);
  float penumbra = perspective ? radius * (a - aBlocker) / max(aBlocker, view.z)
                               : radius * (a - aBlocker);
  float kernel = clamp(penumbra / texelWorld, 0.5, 128.0);
  int taps = clamp(int(ceil(kernel * 0.25)) + 1, max(taps0, 4), 12);
  float tapStep = 2.0 * kernel / float(taps - 1);
  float start = -0.5 * tapStep * float(taps - 1);
  int lit = 0;
  for (int b = 0; b < taps; ++b) {
    int j = int(floor(mp.y + start + tapStep * float(b)));
    for (int c = 0; c < taps; ++c) {
      int i = int(floor(mp.x + start + tapStep * float(c)));
      float d = shadowDepth(map, i, j, layer, size);
      lit += shadowOccludes(i, j, d, mp, view, perspective, a, zRef, gx, gy, side, front,
                            coneScale) ? 0 : 1;
    }
  }
  return float(lit) / float(taps * taps) * horizon;
}
// Light l's visibility (0...1) from eye-space point p on a plane of unit normal nPlane.
float shadowLookup(int l, highp sampler2DArray map, vec3 p, vec3 nPlane) {
  int k = shadowViewOf(l, p);
  ivec4 kind = shadowLights[l].kind;
  int size = kind.y;
  float fsize = float(size);
  bool perspective = kind.z != 0;
  mat4 m = shadowLights[l].clipFromEye[k];
  vec4 view = shadowLights[l].view[k];  // zA, zB, near, texel
  vec4 f = shadowLights[l].params;      // bias, slope bias, taps, radius
  vec4 mp = shadowToMap(m, p, fsize);
  if (!(mp.w > 0.0 && mp.x >= 0.0 && mp.x < fsize && mp.y >= 0.0 && mp.y < fsize &&
        mp.z >= 0.0 && mp.z <= 1.0)) {
    return 1.0;  // off the map: nothing drawn there shadows it
  }
  vec3 slope = shadowSlope(m, view, fsize, perspective, p, mp, nPlane);
  // The receiver's light depth a, moved `bias` towards the light along the ray.
  float a, aBiased, depthPerTexel;
  if (perspective) {
    a = mp.w;
    vec3 d = p - shadowLights[l].light.xyz;
    float r = sqrt(d.x * d.x + (d.y * d.y + d.z * d.z));
    aBiased = r > 0.0 ? a * (1.0 - f.x / r) : a;
    depthPerTexel = (0.5 * abs(view.y) * view.w) * (1.0 / mp.w);
  } else {
    a = ((2.0 * mp.z - 1.0) - view.x) / view.y;
    aBiased = a - f.x;
    depthPerTexel = 0.5 * abs(view.y) * view.w;
  }
  aBiased = max(aBiased, view.z);
  float ndc = perspective ? view.x + view.y / aBiased : (view.y * aBiased + view.x);
  float zBiased = ndc * 0.5 + 0.5;
  // The steepest slope kept: 10 texels of depth per texel (84 degrees); edge on takes that.
  float maxSlope = 10.0 * depthPerTexel;
  float gx = maxSlope, gy = maxSlope;
  if (slope.z == 0.0) {
    gx = clamp(slope.x, -maxSlope, maxSlope);
    gy = clamp(slope.y, -maxSlope, maxSlope);
  }
  float zRef = zBiased - f.y * max(abs(gx), abs(gy));
  int n = max(int(f.z), 1);
  if (f.w > 0.0) {
    return shadowPcss(map, k, size, view, perspective, m, p, nPlane, shadowLights[l].light.xyz,
                      mp, a, f.x, zRef, gx, gy, f.w, n);
  }
  // PCF: n x n taps one texel apart, the plane's depth at each texel's centre against its texel.
  float start = 0.5 * float(n - 1);
  float fi0 = floor(mp.x - start), fj0 = floor(mp.y - start);
  int i0 = int(fi0), j0 = int(fj0);
  float base = gx * (fi0 + 0.5 - mp.x) + (gy * (fj0 + 0.5 - mp.y) + zRef);
  float lit = 0.0;
  for (int b = 0; b < n; ++b) {
    float rowZ = gy * float(b) + base;
    for (int c = 0; c < n; ++c) {
      float receiver = gx * float(c) + rowZ;
      lit += receiver <= shadowDepth(map, i0 + c, j0 + b, k, size) ? 1.0 : 0.0;
    }
  }
  return lit * (1.0 / float(n * n));
}
// The unit normal of the fragment's triangle plane (eye space; zero when degenerate): pEye is
// interpolated on that plane, helper pixels of a quad too.
vec3 shadowPlaneNormal(vec3 p) {
  vec3 n = cross(dFdx(p), dFdy(p));
  float len = length(n);
  return len > 0.0 ? n / len : vec3(0.0);
}
)";

std::string shadowCode(const ShaderKey& key) {
  std::string s =
      "struct ShadowLight {\n"
      "  mat4 clipFromEye[6];  // per view: clip space from eye space\n"
      "  vec4 view[6];         // per view: zA, zB, near, texel\n"
      "  vec4 light;           // eye space: position, or the direction towards a directional\n"
      "  vec4 cascadeEnd;      // eye depths where cascades 0..3 end\n"
      "  vec4 params;          // bias, slope bias, taps per side, PCSS radius (0: PCF)\n"
      "  ivec4 kind;           // views, texels per side, perspective, select\n"
      "};\n";
  s += fmt::format(
      "layout(std140) uniform Shadows {{\n"
      "  mat4 shadowWorldFromEye;\n"
      "  ShadowLight shadowLights[{}];\n"
      "}};\n",
      key.shadowCount());
  for (int k = 0; k < key.shadowCount(); ++k) {
    s += fmt::format("uniform highp sampler2DArray shadowMap{};\n", k);
  }
  s += kShadowLookup;
  return s;
}

// The fragment stage's visibilities: `float shadowVisK` for the K-th light with maps.
std::string shadowVisibilitiesCode(const ShaderKey& key, const char* pEye) {
  // Derivatives first, in uniform control flow.
  std::string s = fmt::format("  vec3 shadowNormal = shadowPlaneNormal({});\n", pEye);
  for (int k = 0; k < key.shadowCount(); ++k) {
    s += fmt::format("  float shadowVis{0} = shadowLookup({0}, shadowMap{0}, {1}, shadowNormal);\n",
                     k, pEye);
  }
  return s;
}

// The layout of one side's shares in vec4 varyings: base RGBA at 0, under separate specular the
// base secondary RGB at 4, then RGB per light with maps (and its secondary RGB after them all).
struct ShareLayout {
  int base = 0, baseSecondary = -1, light = 4, secondary = -1, floats = 4;
  explicit ShareLayout(const ShaderKey& key) {
    const int n = key.shadowCount();
    if (key.separateSpecular) baseSecondary = 4, light = 7;
    floats = light + 3 * n;
    if (key.separateSpecular) secondary = floats, floats += 3 * n;
  }
  int slots() const { return (floats + 3) / 4; }
  // The vertex stage's expression for float f.
  std::string source(const ShaderKey& key, int f) const {
    if (f >= floats) return "0.0";
    if (f < 4) return fmt::format("shareBase[{}]", f);
    if (baseSecondary >= 0 && f < light) return fmt::format("shareBaseSecondary[{}]", f - 4);
    if (f < light + 3 * key.shadowCount()) {
      return fmt::format("shareLight[{}][{}]", (f - light) / 3, (f - light) % 3);
    }
    return fmt::format("shareSecondary[{}][{}]", (f - secondary) / 3, (f - secondary) % 3);
  }
};

// The vertex stage's shares (lighting/shade.h, shadeShares) of the per-vertex models under shadow
// maps: lightShares() fills shareBase (RGB unclamped, A the clamped diffuse alpha), shareLight[k]
// (and shareSecondary[k], shareBaseSecondary under separate specular); sharesFront and sharesBack
// take a side's material as shadeFront and shadeBack do.
std::string sharesFunctions(const ShaderKey& key) {
  const int n = key.shadowCount();
  std::string slots;
  int k = 0;
  for (int e = 0; e < key.lightCount; ++e) {
    const bool on = e < 64 && (key.shadowLights >> e) & 1u;
    slots += fmt::format("{}{}", e ? ", " : "", on ? k++ : -1);
  }
  std::string s;
  s += fmt::format("const int kShadowSlot[{0}] = int[{0}]({1});\n", key.lightCount, slots);
  s += fmt::format("vec4 shareBase;\nvec3 shareLight[{}];\n", n);
  if (key.separateSpecular) {
    s += fmt::format("vec3 shareBaseSecondary;\nvec3 shareSecondary[{}];\n", n);
  }
  s += "void lightShares(Material m, vec3 p, vec3 n) {\n"
       "  vec3 primary = m.emission.rgb + m.ambient.rgb * lightModelAmbient.rgb;\n"
       "  vec3 secondary = vec3(0.0);\n"
       "  vec3 unshadowed = vec3(0.0);\n";
  s += fmt::format("  for (int k = 0; k < {}; ++k) {{\n    shareLight[k] = vec3(0.0);\n", n);
  if (key.separateSpecular) s += "    shareSecondary[k] = vec3(0.0);\n";
  s += "  }\n";
  s += lightLoop(key, LoopTerms::Shares);
  s += "  shareBase = vec4(primary + unshadowed, clamp01(m.diffuse.a));\n";
  if (key.separateSpecular) s += "  shareBaseSecondary = secondary;\n";
  s += "}\n";
  s += "void sharesFront(vec3 pEye, vec3 nEye, vec4 color) {\n"
       "  Material m = frontMaterial;\n";
  s += colorMaterialCode(key, Face::Front);
  s += "  lightShares(m, pEye, nEye);\n}\n";
  if (key.twoSide) {
    s += "void sharesBack(vec3 pEye, vec3 nEye, vec4 color) {\n"
         "  Material m = backMaterial;\n";
    s += colorMaterialCode(key, Face::Back);
    s += "  lightShares(m, pEye, -nEye);\n}\n";
  }
  return s;
}

// The per-vertex models' shaders under shadow maps: shares in the vertex stage, visibility and
// their combination (combineShares) in the fragment stage.
void generateShareShaders(const ShaderKey& key, ShaderSource& out) {
  std::string& vs = out.vertex;
  std::string& fs = out.fragment;
  const char* q = key.shading == Shading::Flat ? "flat " : "";
  const ShareLayout layout(key);
  const int slots = layout.slots();
  vs += uniformBlocks(key);
  vs += sharesFunctions(key);
  vs += "out vec3 vShadowPEye;\n";
  fs += "in vec3 vShadowPEye;\n";
  for (const char* side : {"Front", "Back"}) {
    if (side[0] == 'B' && !key.twoSide) break;
    for (int i = 0; i < slots; ++i) {
      vs += fmt::format("{}out vec4 v{}Shares{};\n", q, side, i);
      fs += fmt::format("{}in vec4 v{}Shares{};\n", q, side, i);
    }
  }
  vs +=
      "void main() {\n"
      "  vec4 pEye = viewFromObject * vec4(position, 1.0);\n"
      "  vec3 nEye = eyeNormal(normal);\n";
  for (const char* side : {"Front", "Back"}) {
    if (side[0] == 'B' && !key.twoSide) break;
    vs += fmt::format("  shares{}(pEye.xyz, nEye, color);\n", side);
    for (int i = 0; i < slots; ++i) {
      vs += fmt::format("  v{}Shares{} = vec4({}, {}, {}, {});\n", side, i,
                        layout.source(key, 4 * i), layout.source(key, 4 * i + 1),
                        layout.source(key, 4 * i + 2), layout.source(key, 4 * i + 3));
    }
  }
  vs += "  vShadowPEye = pEye.xyz;\n";
  if (key.texture) vs += "  vTexcoord = texcoord;\n";
  vs += "  gl_Position = clipFromView * pEye;\n}\n";

  fs += uniformBlocks(key);
  fs += shadowCode(key);
  fs += "void main() {\n";
  fs += shadowVisibilitiesCode(key, "vShadowPEye");
  // Two-sided: back-facing polygons take the back shares (GL 2.1 §2.14.1).
  for (int i = 0; i < slots; ++i) {
    fs += key.twoSide ? fmt::format(
                            "  vec4 s{0} = gl_FrontFacing ? vFrontShares{0} : "
                            "vBackShares{0};\n",
                            i)
                      : fmt::format("  vec4 s{0} = vFrontShares{0};\n", i);
  }
  auto at = [](int f) { return fmt::format("s{}[{}]", f / 4, f % 4); };
  auto rgb = [&](int f) { return fmt::format("vec3({}, {}, {})", at(f), at(f + 1), at(f + 2)); };
  // combineShares: clamp01(base + sum of v_k share_k), in the lights' order.
  fs += fmt::format("  vec3 sum = {};\n", rgb(layout.base));
  for (int k = 0; k < key.shadowCount(); ++k) {
    fs += fmt::format("  sum += shadowVis{} * {};\n", k, rgb(layout.light + 3 * k));
  }
  fs += fmt::format("  vec4 primary = vec4(clamp01(sum), clamp01({}));\n", at(3));
  if (key.separateSpecular) {
    fs += fmt::format("  vec3 secondarySum = {};\n", rgb(layout.baseSecondary));
    for (int k = 0; k < key.shadowCount(); ++k) {
      fs += fmt::format("  secondarySum += shadowVis{} * {};\n", k, rgb(layout.secondary + 3 * k));
    }
    fs += "  vec4 secondary = vec4(clamp01(secondarySum), 0.0);\n";
  } else {
    fs += "  vec4 secondary = vec4(0.0);\n";
  }
  fs += colorSumCode(key);
  fs += "}\n";
}

}  // namespace

ShaderKey makeShaderKey(const Scene& scene, const Object& object) {
  ShaderKey k;
  k.variant = scene.variant;
  k.shading = scene.shading;
  k.lightCount = 0;
  for (const Light& l : scene.lighting.lights) k.lightCount += l.enabled() ? 1 : 0;
  k.localViewer = scene.lighting.model.localViewer;
  k.twoSide = scene.lighting.model.twoSide;
  k.separateSpecular = scene.lighting.model.colorControl == ColorControl::SeparateSpecularColor;
  if (object.colorMaterial.enabled) k.colorMaterial = object.colorMaterial;
  k.texture = object.texture != nullptr;
  if (k.texture) k.texEnv = object.texEnv;
  k.normalize = scene.raster.normalize;
  k.shadowLights = shadowMapLights(scene);
  k.shadowScalesAmbient = k.shadowLights != 0 && scene.shadows.scalesAmbient;
  return k;
}

std::uint64_t shadowMapLights(const Scene& scene) {
  std::uint64_t mask = 0;
  int e = 0;
  for (std::size_t i = 0; i < scene.lighting.lights.size(); ++i) {
    if (!scene.lighting.lights[i].enabled()) continue;
    if (e < 64 &&
        shadowMode(scene.shadows, lightShadow(scene.lightShadows, i)) == ShadowMode::Map) {
      mask |= std::uint64_t{1} << e;
    }
    ++e;
  }
  return mask;
}

std::string describe(const ShaderKey& k) {
  std::string s = fmt::format("{} {} {} light{}", name(k.shading),
                              k.variant == LightingVariant::OpenGL ? "opengl" : "textbook",
                              k.lightCount, k.lightCount == 1 ? "" : "s");
  if (k.localViewer) s += " local-viewer";
  if (k.twoSide) s += " two-side";
  if (k.separateSpecular) s += " separate-specular";
  if (k.colorMaterial.enabled) {
    s += fmt::format(" color-material:{}:{}",
                     k.colorMaterial.face == Face::Front  ? "front"
                     : k.colorMaterial.face == Face::Back ? "back"
                                                          : "front-and-back",
                     name(k.colorMaterial.mode));
  }
  if (k.texture) s += fmt::format(" tex:{}", name(k.texEnv));
  if (!k.normalize) s += " no-normalize";
  if (k.shadowLights != 0) {
    s += " shadow-maps:";
    for (int e = 0; e < 64; ++e) {
      if ((k.shadowLights >> e) & 1u) s += fmt::format("{}{}", s.back() == ':' ? "" : ",", e);
    }
    if (k.shadowScalesAmbient) s += " shadow-scales-ambient";
  }
  return s;
}

int shareVaryingVectors(const ShaderKey& key) {
  if (key.shadowLights == 0 || key.shading == Shading::Phong) return 0;
  return 1 + ShareLayout(key).slots() * (key.twoSide ? 2 : 1) + (key.texture ? 1 : 0);
}

std::string lightingFunctions(const ShaderKey& key) {
  std::string s = uniformBlocks(key);
  // Phong under shadow maps: each light's visibility, set before shading (1 without a map).
  if (loopTermsOf(key) == LoopTerms::Visibility) {
    s += fmt::format("float lightVisibility[{}];\n", key.lightCount);
  }
  return s + lightSideFunction(key) + shadeFunctions(key);
}

ShaderSource generateShaders(const ShaderKey& key, GlslDialect dialect) {
  ShaderSource out;
  std::string& vs = out.vertex;
  std::string& fs = out.fragment;
  vs = header(dialect);
  fs = header(dialect);
  vs += vertexPrelude(key);
  if (key.texture) {
    vs += "out vec2 vTexcoord;\n";
    fs += "in vec2 vTexcoord;\nuniform sampler2D tex;\n";
  }
  fs += "layout(location = 0) out vec4 fragColor;\n";

  if (key.shading == Shading::Phong) {
    // Per-pixel lighting: eye position, normal and colour interpolated (perspective-correct),
    // the normal renormalized (a zero normal stays zero), as render.cpp's Phong path.
    vs += "out vec3 vPEye;\nout vec3 vNEye;\nout vec4 vColor;\n";
    vs +=
        "void main() {\n"
        "  vec4 pEye = viewFromObject * vec4(position, 1.0);\n"
        "  vPEye = pEye.xyz;\n"
        "  vNEye = eyeNormal(normal);\n"
        "  vColor = color;\n";
    if (key.texture) vs += "  vTexcoord = texcoord;\n";
    vs += "  gl_Position = clipFromView * pEye;\n}\n";

    fs += "in vec3 vPEye;\nin vec3 vNEye;\nin vec4 vColor;\n";
    fs += lightingFunctions(key);
    if (key.shadowLights != 0) fs += shadowCode(key);
    fs +=
        "void main() {\n"
        "  float len = length(vNEye);\n"
        "  vec3 n = len > 0.0 ? vNEye / len : vNEye;\n";
    if (key.shadowLights != 0) {
      fs += shadowVisibilitiesCode(key, "vPEye");
      int k = 0;
      for (int e = 0; e < key.lightCount; ++e) {
        const bool on = e < 64 && (key.shadowLights >> e) & 1u;
        fs += on ? fmt::format("  lightVisibility[{}] = shadowVis{};\n", e, k++)
                 : fmt::format("  lightVisibility[{}] = 1.0;\n", e);
      }
    }
    fs += key.twoSide ? "  SideColors c = gl_FrontFacing ? shadeFront(vPEye, n, vColor)\n"
                        "                                : shadeBack(vPEye, n, vColor);\n"
                      : "  SideColors c = shadeFront(vPEye, n, vColor);\n";
    fs += "  vec4 primary = c.primary;\n  vec4 secondary = c.secondary;\n";
    fs += colorSumCode(key);
    fs += "}\n";
    return out;
  }

  // Per-vertex lighting under shadow maps: shares (render.cpp's per-pixel path with shares).
  if (key.shadowLights != 0) {
    generateShareShaders(key, out);
    return out;
  }
  // Per-vertex lighting. Flat: `flat` outputs take the provoking vertex's colour, the last
  // vertex of each triangle (GL 2.1 §2.14.7; GL and GLES default), as render.cpp does.
  const char* q = key.shading == Shading::Flat ? "flat " : "";
  vs += lightingFunctions(key);
  vs += fmt::format("{0}out vec4 vFrontPrimary;\n{0}out vec4 vFrontSecondary;\n", q);
  fs += fmt::format("{0}in vec4 vFrontPrimary;\n{0}in vec4 vFrontSecondary;\n", q);
  if (key.twoSide) {
    vs += fmt::format("{0}out vec4 vBackPrimary;\n{0}out vec4 vBackSecondary;\n", q);
    fs += fmt::format("{0}in vec4 vBackPrimary;\n{0}in vec4 vBackSecondary;\n", q);
  }
  vs +=
      "void main() {\n"
      "  vec4 pEye = viewFromObject * vec4(position, 1.0);\n"
      "  vec3 nEye = eyeNormal(normal);\n"
      "  SideColors front = shadeFront(pEye.xyz, nEye, color);\n"
      "  vFrontPrimary = front.primary;\n"
      "  vFrontSecondary = front.secondary;\n";
  if (key.twoSide) {
    vs +=
        "  SideColors back = shadeBack(pEye.xyz, nEye, color);\n"
        "  vBackPrimary = back.primary;\n"
        "  vBackSecondary = back.secondary;\n";
  }
  if (key.texture) vs += "  vTexcoord = texcoord;\n";
  vs += "  gl_Position = clipFromView * pEye;\n}\n";

  fs += "void main() {\n";
  // Two-sided: back-facing polygons take the back colours (GL 2.1 §2.14.1); one-sided, the
  // front colours serve both.
  fs += key.twoSide ? "  vec4 primary = gl_FrontFacing ? vFrontPrimary : vBackPrimary;\n"
                      "  vec4 secondary = gl_FrontFacing ? vFrontSecondary : vBackSecondary;\n"
                    : "  vec4 primary = vFrontPrimary;\n  vec4 secondary = vFrontSecondary;\n";
  fs += colorSumCode(key);
  fs += "}\n";
  return out;
}

ShaderSource generateLightingProbe(const ShaderKey& key, GlslDialect dialect) {
  ShaderSource out;
  out.vertex = header(dialect);
  out.vertex +=
      "layout(location = 0) in vec3 pEye;\n"
      "layout(location = 1) in vec3 nEye;\n"
      "layout(location = 2) in vec4 color;\n"
      "out vec4 frontPrimary;\n"
      "out vec4 frontSecondary;\n"
      "out vec4 backPrimary;\n"
      "out vec4 backSecondary;\n";
  const bool visibility = loopTermsOf(key) == LoopTerms::Visibility;
  if (visibility) out.vertex += "layout(location = 3) in vec4 visibility;\n";
  out.vertex += lightingFunctions(key);
  out.vertex += "void main() {\n";
  if (visibility) {
    // The first four lights with maps take the input's visibilities, the others 1.
    int k = 0;
    for (int e = 0; e < key.lightCount; ++e) {
      const bool on = e < 64 && (key.shadowLights >> e) & 1u;
      out.vertex += on && k < 4 ? fmt::format("  lightVisibility[{}] = visibility[{}];\n", e, k)
                                : fmt::format("  lightVisibility[{}] = 1.0;\n", e);
      k += on ? 1 : 0;
    }
  }
  out.vertex +=
      "  SideColors f = shadeFront(pEye, nEye, color);\n"
      "  frontPrimary = f.primary;\n"
      "  frontSecondary = f.secondary;\n";
  out.vertex += key.twoSide ? "  SideColors b = shadeBack(pEye, nEye, color);\n"
                            : "  SideColors b = f;  // one-sided: back == front, as shade()\n";
  out.vertex +=
      "  backPrimary = b.primary;\n"
      "  backSecondary = b.secondary;\n"
      "  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);\n"
      "}\n";
  out.fragment = header(dialect);
  out.fragment +=
      "layout(location = 0) out vec4 fragColor;\nvoid main() { fragColor = vec4(0.0); }\n";
  return out;
}

}  // namespace lightlab::gpu

namespace lightlab::gpu {

ShaderSource generateSharesProbe(const ShaderKey& key, GlslDialect dialect) {
  ShaderSource out;
  out.vertex = header(dialect);
  out.vertex +=
      "layout(location = 0) in vec3 pEye;\n"
      "layout(location = 1) in vec3 nEye;\n"
      "layout(location = 2) in vec4 color;\n"
      "out vec4 sharesBase;\n"
      "out vec3 sharesBaseSecondary;\n";
  for (int k = 0; k < 4; ++k)
    out.vertex += fmt::format("out vec3 sharesLight{}, sharesSecondary{};\n", k, k);
  out.vertex += uniformBlocks(key);
  out.vertex += sharesFunctions(key);
  out.vertex +=
      "void main() {\n"
      "  sharesFront(pEye, nEye, color);\n"
      "  sharesBase = shareBase;\n";
  out.vertex += key.separateSpecular ? "  sharesBaseSecondary = shareBaseSecondary;\n"
                                     : "  sharesBaseSecondary = vec3(0.0);\n";
  for (int k = 0; k < 4; ++k) {
    const bool has = k < key.shadowCount();
    out.vertex += has ? fmt::format("  sharesLight{0} = shareLight[{0}];\n", k)
                      : fmt::format("  sharesLight{} = vec3(0.0);\n", k);
    out.vertex += has && key.separateSpecular
                      ? fmt::format("  sharesSecondary{0} = shareSecondary[{0}];\n", k)
                      : fmt::format("  sharesSecondary{} = vec3(0.0);\n", k);
  }
  out.vertex += "  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);\n}\n";
  out.fragment = header(dialect);
  out.fragment +=
      "layout(location = 0) out vec4 fragColor;\nvoid main() { fragColor = vec4(0.0); }\n";
  return out;
}

}  // namespace lightlab::gpu
