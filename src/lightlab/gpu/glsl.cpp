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

// The loop over the key.lightCount (> 0) enabled lights inside lightSide(): one light's
// contribution added to `primary` and `secondary`, as evaluateLight of shade.cpp.
std::string lightLoop(const ShaderKey& key) {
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
       "    if (scale == 0.0) continue;  // nothing, not even 0 * inf\n"
       "    primary += scale * m.ambient.rgb * lights[i].ambient.rgb;\n"
       "    primary += scale * nDotL * m.diffuse.rgb * lights[i].diffuse.rgb;\n";
  s += key.separateSpecular
           ? "    secondary += scale * f * m.specular.rgb * lights[i].specular.rgb;\n"
           : "    primary += scale * f * m.specular.rgb * lights[i].specular.rgb;\n";
  s += "  }\n";
  return s;
}

// `SideColors lightSide(Material m, vec3 p, vec3 n)`: one side lit (evaluateSide of shade.cpp).
std::string lightSideFunction(const ShaderKey& key) {
  std::string s;
  s += "SideColors lightSide(Material m, vec3 p, vec3 n) {\n"
       "  vec3 primary = m.emission.rgb + m.ambient.rgb * lightModelAmbient.rgb;\n"
       "  vec3 secondary = vec3(0.0);\n";
  if (key.lightCount > 0) s += lightLoop(key);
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
  return k;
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
  return s;
}

std::string lightingFunctions(const ShaderKey& key) {
  return uniformBlocks(key) + lightSideFunction(key) + shadeFunctions(key);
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
    fs +=
        "void main() {\n"
        "  float len = length(vNEye);\n"
        "  vec3 n = len > 0.0 ? vNEye / len : vNEye;\n";
    fs += key.twoSide ? "  SideColors c = gl_FrontFacing ? shadeFront(vPEye, n, vColor)\n"
                        "                                : shadeBack(vPEye, n, vColor);\n"
                      : "  SideColors c = shadeFront(vPEye, n, vColor);\n";
    fs += "  vec4 primary = c.primary;\n  vec4 secondary = c.secondary;\n";
    fs += colorSumCode(key);
    fs += "}\n";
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
  out.vertex += lightingFunctions(key);
  out.vertex +=
      "void main() {\n"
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
