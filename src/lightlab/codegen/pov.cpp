#include "lightlab/codegen/pov.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "lightlab/geometry/normals.h"

namespace lightlab::codegen {
namespace {

// POV-Ray's axes are left-handed (x right, y up, z into the screen). Every position, direction
// and normal is written mirrored in z, and every matrix conjugated by the mirror (F·M·F), so
// that POV-Ray's left-handed picture of the mirrored scene is our right-handed picture.
constexpr glm::mat4 kMirror{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1};

glm::vec3 mirror(const glm::vec3& v) {
  return {v.x, v.y, -v.z};
}

// The shortest decimal that reads back as the same float (POV-Ray parses doubles).
std::string num(float v) {
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("POV-Ray: {} is not finite", v));
  return fmt::format("{}", v == 0.0f ? 0.0f : v);
}

std::string vec(const glm::vec3& v) {
  return fmt::format("<{}, {}, {}>", num(v.x), num(v.y), num(v.z));
}

std::string rgb(const glm::vec3& c) {
  return "rgb " + vec(c);
}

// POV-Ray's `matrix <…>` is row-vector (p' = p·M) with the translation last: its 12 numbers are
// the first three rows of each column of our column-vector matrix, column by column.
std::string povMatrix(const glm::mat4& m) {
  std::string s = "matrix <";
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) {
      s += num(m[c][r]);
      if (c != 3 || r != 2) s += ", ";
    }
  }
  return s + ">";
}

// A comment line's text: no line breaks or other control characters.
std::string commentText(std::string_view s) {
  std::string out;
  for (const char ch : s) out += static_cast<unsigned char>(ch) < 0x20 ? ' ' : ch;
  return out;
}

// World-space bounds of every object (the corners of each mesh's object-space box): where
// directional lights are put (outside) and the distances attenuations are fitted over.
struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
  bool empty() const { return lo.x > hi.x; }
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
};

Bounds sceneBounds(const Scene& scene) {
  Bounds world;
  for (const Object& o : scene.objects) {
    if (!o.mesh || o.mesh->positions.empty()) continue;
    Bounds local;
    for (const glm::vec3& p : o.mesh->positions) local.add(p);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 corner((k & 1) ? local.hi.x : local.lo.x, (k & 2) ? local.hi.y : local.lo.y,
                             (k & 4) ? local.hi.z : local.lo.z);
      world.add(glm::vec3(o.worldFromObject * glm::vec4(corner, 1.0f)));
    }
  }
  return world;
}

// OpenGL's attenuation 1/(k0 + k1·d + k2·d²) as POV-Ray's 2/(1 + (d/D)^P) times a colour scale.
struct Fade {
  bool on = false;
  double distance = 0, power = 0;
  double scale = 1;  ///< multiplies the light's colour
  bool exact = true;
};

// Both forms are 1/k0 at d = 0 with scale 1/(2·k0). Writing q(d) = (k1·d + k2·d²)/k0, OpenGL's
// is (1/k0)/(1 + q(d)) and POV-Ray's (1/k0)/(1 + (d/D)^P): exact for k1 = 0 (P = 2, D² = k0/k2)
// or k2 = 0 (P = 1, D = k0/k1). With both, (d/D)^P = q(d) is solved at the nearest and farthest
// distances d1, d2 from the light to the scene's bounds: exact at 0, d1 and d2, P in [1, 2]
// between (ln q is between slopes 1 and 2 in ln d).
Fade fitFade(const Light& l, const glm::vec3& pWorld, const Bounds& bounds) {
  const double k0 = l.constantAttenuation(), k1 = l.linearAttenuation(),
               k2 = l.quadraticAttenuation();
  Fade f;
  if (k1 == 0 && k2 == 0) {
    f.scale = k0 > 0 ? 1.0 / k0 : 1e6;  // k0 = 0 too: OpenGL divides by zero; "very bright"
    f.exact = k0 > 0;
    return f;
  }
  double d1 = 1, d2 = 10;
  if (!bounds.empty()) {
    const glm::vec3 nearest = glm::clamp(pWorld, bounds.lo, bounds.hi);
    d2 = 0;
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 c((k & 1) ? bounds.hi.x : bounds.lo.x, (k & 2) ? bounds.hi.y : bounds.lo.y,
                        (k & 4) ? bounds.hi.z : bounds.lo.z);
      d2 = std::max(d2, double(glm::length(c - pWorld)));
    }
    d2 = std::max(d2, 1e-3);
    d1 = std::clamp(double(glm::length(nearest - pWorld)), 0.05 * d2, 0.5 * d2);
  }
  double k0e = k0;
  if (k0e <= 0) {  // 1/(k1·d + k2·d²) is unbounded at 0: a k0 a thousandth of the rest at d1
    k0e = 1e-3 * (k1 * d1 + k2 * d1 * d1);
    f.exact = false;
  }
  f.on = true;
  f.scale = 1.0 / (2.0 * k0e);
  if (k2 == 0) {
    f.power = 1;
    f.distance = k0e / k1;
  } else if (k1 == 0) {
    f.power = 2;
    f.distance = std::sqrt(k0e / k2);
  } else {
    const double q1 = (k1 * d1 + k2 * d1 * d1) / k0e, q2 = (k1 * d2 + k2 * d2 * d2) / k0e;
    f.power = std::clamp((std::log(q2) - std::log(q1)) / (std::log(d2) - std::log(d1)), 1.0, 2.0);
    f.distance = d1 / std::pow(q1, 1.0 / f.power);
    f.exact = false;
  }
  return f;
}

// A pigment channel POV-Ray multiplies ambient and emission by: the diffuse colour, or a small
// floor where it is 0 (or negative), so that ambient/pigment can still give any ambient
// colour; the floor's own diffuse light is below 1e-4 per unit of light (invisible in 8 bits).
constexpr float kPigmentFloor = 1e-4f;

glm::vec3 pigmentOf(const glm::vec3& diffuse) {
  return glm::max(diffuse, glm::vec3(kPigmentFloor));
}

float mean(const glm::vec3& c) {
  return (c.r + c.g + c.b) / 3.0f;
}

// The material an object's vertex colour makes under colour material (GL 2.1 §2.14.3).
Material tracked(Material m, const ColorMaterial& cm, const glm::vec4& color) {
  if (!cm.enabled) return m;
  switch (cm.mode) {
    case ColorMaterialMode::Emission:
      m.setEmission(color);
      break;
    case ColorMaterialMode::Ambient:
      m.setAmbient(color);
      break;
    case ColorMaterialMode::Diffuse:
      m.setDiffuse(color);
      break;
    case ColorMaterialMode::Specular:
      m.setSpecular(color);
      break;
    case ColorMaterialMode::AmbientAndDiffuse:
      m.setAmbientAndDiffuse(color);
      break;
  }
  return m;
}

bool reflects(const Optics& o) {
  return o.reflectance != glm::vec3(0.0f);
}
bool transmits(const Optics& o) {
  return o.transmittance != glm::vec3(0.0f);
}

// One POV-Ray texture for an OpenGL material. POV-Ray's colour at a point is
//   pigment·(ambient·ambient_light + emission + Σ diffuse·light·(N·L)) + Σ
//   specular·light·(N·H)^(1/roughness)
// with the pigment the diffuse colour, `diffuse 1`, ambient = Ka/pigment, emission = Ke/pigment,
// specular the mean of Ks and roughness 1/shininess: GL 2.1 §2.14.1's terms one by one. The
// optics add `reflection` (the reflectance; with Fresnel, scaled by POV-Ray's Fresnel term of
// the interior's ior, and conserve_energy taking the reflected share from the transmitted one)
// and the pigment's transmit (the mean transmittance).
std::string povTexture(const Material& m, const Optics& optics) {
  const glm::vec3 pigment = pigmentOf(glm::vec3(m.diffuse()));
  std::string p = rgb(pigment);
  if (transmits(optics)) {
    p = fmt::format("rgbt <{}, {}, {}, {}>", num(pigment.r), num(pigment.g), num(pigment.b),
                    num(mean(optics.transmittance)));
  }
  std::string s =
      fmt::format("texture {{ pigment {{ {} }} finish {{ ambient {} emission {} diffuse 1", p,
                  rgb(glm::vec3(m.ambient()) / pigment), rgb(glm::vec3(m.emission()) / pigment));
  const float specular = mean(glm::vec3(m.specular()));
  if (specular > 0.0f) {
    // (N·H)^0 = 1: a roughness so large that the exponent is 1e-6.
    const float roughness = m.shininess() > 0.0f ? 1.0f / m.shininess() : 1e6f;
    s += fmt::format(" specular {} roughness {}", num(specular), num(roughness));
  }
  if (reflects(optics)) {
    s += optics.fresnel ? fmt::format(" reflection {{ rgb 0, {} fresnel on }} conserve_energy",
                                      rgb(optics.reflectance))
                        : fmt::format(" reflection {}", rgb(optics.reflectance));
  }
  return s + " } }";
}

bool hasSpecular(const Material& m) {
  return mean(glm::vec3(m.specular())) > 0.0f;
}

// A directional light's spot factor: the spot applies to it too, with the same angle everywhere
// (GL 2.1 §2.14.1: P_pli·V is then −VP), so it is a constant on its colour. 1 for no spot.
float directionalSpot(const Light& l) {
  if (!l.isSpot() || glm::vec3(l.position()) == glm::vec3(0.0f) ||
      l.spotDirection() == glm::vec3(0.0f)) {
    return 1.0f;
  }
  const float c =
      glm::dot(-glm::normalize(glm::vec3(l.position())), glm::normalize(l.spotDirection()));
  return c >= l.cosSpotCutoff() ? std::pow(std::max(c, 0.0f), l.spotExponent()) : 0.0f;
}

// Whether any enabled light casts shadows (by map or by ray: POV-Ray traces them all).
bool shadowsOn(const Scene& scene) {
  for (std::size_t i = 0; i < scene.lighting.lights.size(); ++i) {
    if (scene.lighting.lights[i].enabled() &&
        shadowMode(scene.shadows, lightShadow(scene.lightShadows, i)) != ShadowMode::Off) {
      return true;
    }
  }
  return false;
}

using Notes = std::vector<std::string>;

// The shading model's and the lighting equation's notes.
void shadingNotes(const Scene& scene, Notes& notes) {
  if (scene.shading == Shading::Gouraud) {
    notes.push_back(
        "Gouraud shading: POV-Ray has none; lit per pixel with the interpolated vertex normals "
        "(Phong shading).");
  } else if (scene.shading == Shading::Flat || scene.shading == Shading::Interpolated) {
    notes.push_back(fmt::format(
        "{} shading: lit per pixel with one normal per triangle ({}), so point and spot lights "
        "and highlights vary across a triangle.",
        scene.shading == Shading::Flat ? "Flat" : "Interpolated",
        scene.shading == Shading::Flat ? "the provoking vertex's" : "its face normal"));
  }
  if (scene.variant == LightingVariant::Textbook) {
    notes.push_back(
        "The textbook lighting equation: POV-Ray's highlight uses the half vector and its "
        "attenuation is not clamped; drawn with OpenGL's equation.");
  }
}

// Whether any object's front or back material has a highlight.
bool anySpecular(const Scene& scene) {
  bool any = false;
  for (const Object& o : scene.objects) {
    for (const Material* m : {&o.front, &o.back}) any = any || hasSpecular(*m);
  }
  return any;
}

// The materials' notes: textures, coloured highlights, the infinite viewer.
void materialNotes(const Scene& scene, Notes& notes) {
  bool colouredSpecular = false, textured = false;
  for (const Object& o : scene.objects) {
    for (const Material* m : {&o.front, &o.back}) {
      const glm::vec3 ks(m->specular());
      colouredSpecular = colouredSpecular || ks.r != ks.g || ks.g != ks.b;
    }
    textured = textured || o.texture != nullptr;
  }
  if (textured) {
    notes.push_back(
        "Textures: not exported; textured objects are drawn with their material alone.");
  }
  if (colouredSpecular) {
    notes.push_back(
        "A material's specular colour: POV-Ray's highlight strength is one number (the mean of "
        "the three) times the light's colour.");
  }
  if (anySpecular(scene) && !scene.lighting.model.localViewer) {
    notes.push_back(
        "Infinite viewer: POV-Ray's highlights use the true direction to the eye (OpenGL's local "
        "viewer).");
  }
}

// The rasterizer's state POV-Ray has no counterpart for: depth test, culling, two sides.
void rasterNotes(const Scene& scene, Notes& notes) {
  if (!scene.raster.depthTest || (scene.raster.depthFunc != DepthFunc::Less &&
                                  scene.raster.depthFunc != DepthFunc::LessEqual)) {
    notes.push_back(
        "Depth test: POV-Ray always shows the nearest surface (as GL_LESS does), and has no near "
        "or far plane.");
  }
  if (scene.raster.cull != CullMode::None) {
    notes.push_back(
        "Face culling: POV-Ray has none; the culled faces of open meshes show (closed meshes look "
        "the same).");
  }
  if (scene.lighting.model.twoSide) {
    notes.push_back(
        "Two-sided lighting: POV-Ray lights both sides with the front material (the back "
        "material is not exported).");
  }
}

// The optics' notes: coloured transmittance, Fresnel.
void opticsNotes(const Scene& scene, Notes& notes) {
  bool coloredTransmittance = false, schlick = false;
  for (const Object& o : scene.objects) {
    const glm::vec3 t = o.optics.transmittance;
    coloredTransmittance = coloredTransmittance || t.r != t.g || t.g != t.b;
    schlick = schlick || (o.optics.fresnel && (reflects(o.optics) || transmits(o.optics)));
  }
  if (coloredTransmittance) {
    notes.push_back(
        "Transmittance: POV-Ray's transmit is one number (the mean of the three), and it dims "
        "the surface's own light by as much.");
  }
  if (schlick) {
    notes.push_back(
        "Fresnel: POV-Ray's reflection uses the exact Fresnel equations (not Schlick's), and "
        "conserve_energy for the transmitted share.");
  }
}

// The shadows' notes (when any light casts them), then the antialiasing's.
void shadowAndTraceNotes(const Scene& scene, Notes& notes) {
  if (shadowsOn(scene)) {
    if (scene.shadows.scalesAmbient) {
      notes.push_back("Shadows scaling the ambient term: POV-Ray's shadows leave ambient light.");
    }
    for (std::size_t i = 0; i < scene.lighting.lights.size(); ++i) {
      const LightShadow ls = lightShadow(scene.lightShadows, i);
      if (!scene.lighting.lights[i].enabled()) continue;
      if (shadowMode(scene.shadows, ls) == ShadowMode::Off) {
        notes.push_back(fmt::format(
            "Light {}: its shadows are off, but POV-Ray can only turn off an object's (no_shadow), "
            "not a light's; it casts them.",
            i));
      } else if (shadowMode(scene.shadows, ls) == ShadowMode::Map) {
        notes.push_back(fmt::format(
            "Light {}: shadow map: POV-Ray traces exact shadows (no bias, filter or map size).",
            i));
      }
      if (ls.radius > 0.0f) {
        notes.push_back(
            fmt::format("Light {}: a sphere light is POV-Ray's area_light disc turned to face each "
                        "point (orient), "
                        "with jittered n×n samples.",
                        i));
      }
    }
  }
  if (scene.trace.samples > 1 || scene.trace.adaptive) {
    notes.push_back(
        "Antialiasing: POV-Ray's own supersampling (povArguments: +AM1 or +AM2 with +R), not our "
        "stratified or adaptive pattern.");
  }
}

// The lights' notes: one colour per light, fitted attenuations, ambient terms.
void lightNotes(const Scene& scene, Notes& notes) {
  const bool specular = anySpecular(scene);
  const Bounds bounds = sceneBounds(scene);
  const glm::mat4 worldFromView = glm::inverse(scene.camera.viewFromWorld);
  const LightingState lighting = eyeLighting(scene);
  for (std::size_t i = 0; i < lighting.lights.size(); ++i) {
    const Light& l = lighting.lights[i];
    if (!l.enabled()) continue;
    if (specular && glm::vec3(l.specular()) != glm::vec3(l.diffuse())) {
      notes.push_back(fmt::format(
          "Light {}: POV-Ray has one colour per light; its highlights use the diffuse colour, "
          "not the specular.",
          i));
    }
    if (!l.isDirectional()) {
      const glm::vec3 p(worldFromView * l.position());
      if (!fitFade(l, p / (worldFromView * l.position()).w, bounds).exact) {
        notes.push_back(fmt::format(
            "Light {}: an attenuation with both a linear and a quadratic term (or no constant "
            "one) is POV-Ray's fade_power/fade_distance fitted at the scene's nearest and "
            "farthest distances from the light.",
            i));
      }
      if (glm::vec3(l.ambient()) != glm::vec3(0.0f)) {
        notes.push_back(fmt::format(
            "Light {}: its ambient term is in the global ambient light, without attenuation or "
            "spot factor.",
            i));
      }
    }
  }
}

}  // namespace

std::vector<std::string> povApproximations(const Scene& scene) {
  Notes notes;
  shadingNotes(scene, notes);
  materialNotes(scene, notes);
  rasterNotes(scene, notes);
  opticsNotes(scene, notes);
  shadowAndTraceNotes(scene, notes);
  lightNotes(scene, notes);
  if (scene.toneMap.exposure != 1.0f) {
    notes.push_back(fmt::format(
        "Tone map: POV-Ray has no exposure; its picture is at exposure 1, not {} (the transfer, "
        "File_Gamma, is kept).",
        scene.toneMap.exposure));
  }
  return notes;
}

std::vector<std::string> povArguments(const Scene& scene) {
  std::vector<std::string> args = {fmt::format("+W{}", scene.width),
                                   fmt::format("+H{}", scene.height), "-D"};
  if (scene.trace.adaptive) {  // POV-Ray's adaptive supersampling (method 2)
    args.insert(args.end(), {"+AM2", "+A" + num(scene.trace.threshold),
                             fmt::format("+R{}", scene.trace.adaptiveDepth + 1), "-J"});
  } else if (scene.trace.samples > 1) {  // every pixel (threshold 0), n×n: method 1
    args.insert(args.end(), {"+AM1", "+A0.0", fmt::format("+R{}", scene.trace.samples), "-J"});
  } else {
    args.emplace_back("-A");  // one ray through each pixel centre
  }
  // The scene's tone map's transfer (image/hdr.h): OpenGL's linear bytes, or sRGB-encoded.
  args.emplace_back(scene.toneMap.transfer == ToneTransfer::Srgb ? "File_Gamma=srgb"
                                                                 : "File_Gamma=1.0");
  if (scene.clearColor.a < 1.0f) args.emplace_back("+UA");
  return args;
}

namespace {

void line(std::string& out, std::string_view s) {
  out += s;
  out += '\n';
}

// The comment atop the file: the command line that renders it and the approximations.
void writeHeader(std::string& out, const Scene& scene) {
  line(out, "// POV-Ray 3.7 scene written by `lightlab code --pov` (docs/pov.md: the mapping).");
  std::string command = "// Render: povray +Iscene.pov +Oscene.png";
  for (const std::string& a : povArguments(scene)) command += " " + a;
  line(out, command);
  line(out, "// Our world mirrored in z: POV-Ray's axes are left-handed.");
  for (const std::string& note : povApproximations(scene)) line(out, "// Approximate: " + note);
  line(out, "#version 3.7;");
  line(out, "");
}

// global_settings and the background.
void writeSettings(std::string& out, const Scene& scene, const LightingState& lighting,
                   const PovOptions& options) {
  // Global ambient: the light model's and every enabled light's ambient colour (OpenGL's
  // a_cm·(a_cs + Σ a_cli) for unattenuated lights; finishes carry a_cm / pigment).
  glm::vec3 ambient(lighting.model.ambient());
  for (const Light& l : lighting.lights) {
    if (l.enabled()) {
      ambient += glm::vec3(l.ambient()) * (l.isDirectional() ? directionalSpot(l) : 1.0f);
    }
  }
  line(out, "global_settings {");
  line(out, "  assumed_gamma 1.0");
  if (options.radiosity) {
    // The interreflection is POV-Ray's radiosity: no ambient term (its emission still glows and,
    // in radiosity, lights the others). Its settings: rad_def.inc's Radiosity_Normal (POV-Ray
    // 3.7) with 3 bounces instead of 1 and twice the samples (count 400), for the multiple
    // diffuse interreflection that progressive radiosity converges to; brightness 1 keeps the
    // units (a surface under a hemisphere of colour E shows ρ·E: radiosity.md's units).
    line(out, "  ambient_light 0");
    line(out, "  radiosity {");
    if (options.photons) {
      // docs/photon-mapping.md: about our 48 gather rays, nearly a sample per pixel.
      line(out, "    pretrace_start 0.08 pretrace_end 0.01 count 48 nearest_count 1");
      line(out, "    error_bound 0.1 recursion_limit 3 low_error_factor 0.5 gray_threshold 0");
      line(out, "    minimum_reuse 0.005 brightness 1 adc_bailout 0.005");
    } else {
      line(out, "    pretrace_start 0.08 pretrace_end 0.01 count 400 nearest_count 7");
      line(out, "    error_bound 0.3 recursion_limit 3 low_error_factor 0.75 gray_threshold 0");
      line(out, "    minimum_reuse 0.017 brightness 1 adc_bailout 0.005");
    }
    line(out, "  }");
    // The caustics: photons shot from the lights at the objects with optics (the targets).
    if (options.photons) line(out, "  photons { count 100000 gather 64, 64 media off }");
  } else {
    line(out, fmt::format("  ambient_light {}", rgb(ambient)));
  }
  // POV-Ray's trace level counts the primary ray: bounces + 1.
  line(out, fmt::format("  max_trace_level {}", std::clamp(scene.trace.maxDepth + 1, 1, 256)));
  line(out, "}");
  line(out, "");
  const glm::vec3 clear(scene.clearColor);
  if (scene.clearColor.a < 1.0f) {
    line(out, fmt::format("background {{ rgbt <{}, {}, {}, {}> }}", num(clear.r), num(clear.g),
                          num(clear.b), num(1.0f - scene.clearColor.a)));
  } else {
    line(out, fmt::format("background {{ {} }}", rgb(clear)));
  }
  line(out, "");
}

// The camera at POV-Ray's origin looking down +z with our frustum: the image plane at
// distance 1 spans 2·tan(fovy/2) vertically and aspect times that horizontally (gluPerspective);
// glOrtho's box for an orthographic camera. The mirrored worldFromView carries it.
void writeCamera(std::string& out, const Scene& scene, const glm::mat4& worldFromView) {
  const Camera& cam = scene.camera;
  const float aspect = float(scene.width) / float(scene.height);
  line(out, "camera {");
  if (cam.projection == Projection::Perspective) {
    const float h = 2.0f * std::tan(glm::radians(cam.fovyDegrees) / 2.0f);
    line(out, "  perspective");
    line(out, "  location <0, 0, 0>");
    line(out, "  direction <0, 0, 1>");
    line(out, fmt::format("  right <{}, 0, 0>", num(h * aspect)));
    line(out, fmt::format("  up <0, {}, 0>", num(h)));
  } else {
    const float h = 2.0f * cam.orthoHalfHeight;
    line(out, "  orthographic");
    // Rays start on the near plane.
    line(out, fmt::format("  location <0, 0, {}>", num(cam.nearPlane)));
    line(out, "  direction <0, 0, 1>");
    line(out, fmt::format("  right <{}, 0, 0>", num(h * aspect)));
    line(out, fmt::format("  up <0, {}, 0>", num(h)));
  }
  line(out, fmt::format("  {}", povMatrix(kMirror * worldFromView * kMirror)));
  line(out, "}");
  line(out, "");
}

// A point or spot light's location, spotlight and fade modifiers and its comment line; its
// colour scaled by the fade's.
glm::vec3 positionalLight(std::string& out, const Light& l, std::size_t i, const glm::vec4& pWorld,
                          const glm::mat4& worldFromView, const Bounds& bounds,
                          std::string& modifiers, glm::vec3& colour) {
  const glm::vec3 location = glm::vec3(pWorld) / pWorld.w;
  if (l.isSpot()) {
    // OpenGL's spot factor is max(cos θ, 0)^exponent inside the cutoff and 0 outside:
    // POV-Ray's cos^tightness with radius = falloff = the cutoff (no smooth edge).
    const glm::vec3 dir = glm::mat3(worldFromView) * l.spotDirection();
    modifiers += fmt::format("  spotlight radius {} falloff {} tightness {} point_at {}\n",
                             num(l.spotCutoff()), num(l.spotCutoff()), num(l.spotExponent()),
                             vec(mirror(location + glm::normalize(dir))));
  }
  const Fade f = fitFade(l, location, bounds);
  colour *= float(f.scale);
  if (f.on) {
    modifiers += fmt::format("  fade_distance {} fade_power {}\n", num(float(f.distance)),
                             num(float(f.power)));
  }
  line(out, fmt::format("// light {}: {}, attenuation 1/({} + {} d + {} d^2)", i,
                        l.isSpot() ? "spot" : "point", num(l.constantAttenuation()),
                        num(l.linearAttenuation()), num(l.quadraticAttenuation())));
  return location;
}

// Light i (enabled), from the eye-space light every renderer draws, carried to the world.
void writeLight(std::string& out, const Scene& scene, const Light& l, std::size_t i,
                const glm::mat4& worldFromView, const Bounds& bounds, bool anyShadows) {
  // POV-Ray's light_source: the location, the colour, then the modifiers.
  glm::vec3 colour(l.diffuse());
  const glm::vec4 pWorld = worldFromView * l.position();
  glm::vec3 location;
  std::string modifiers;
  // A zero direction: the lighting core normalizes it to 0 (GL's normalize would give NaNs),
  // so N·L = 0 and the light gives only its ambient term, already in ambient_light. A zero
  // spot direction has no cone POV-Ray can point. Neither is written as a light_source.
  const bool spotless = l.isSpot() && l.spotDirection() == glm::vec3(0.0f);
  if ((l.isDirectional() && glm::vec3(pWorld) == glm::vec3(0.0f)) || spotless) {
    line(out, fmt::format("// light {}: a zero {}; left out (its ambient term is in ambient_light)",
                          i, spotless ? "spot direction" : "direction"));
    return;
  }
  if (l.isDirectional()) {
    // A parallel light from far outside the scene along the direction towards the light.
    const glm::vec3 centre = bounds.empty() ? glm::vec3(0.0f) : (bounds.lo + bounds.hi) * 0.5f;
    const float radius = bounds.empty() ? 1.0f : std::max(glm::length(bounds.hi - bounds.lo), 1.0f);
    const glm::vec3 towards = glm::normalize(glm::vec3(pWorld));
    location = centre + towards * (1000.0f * radius);
    modifiers = fmt::format("  parallel point_at {}\n", vec(mirror(centre)));
    line(out, fmt::format("// light {}: directional", i));
    colour *= directionalSpot(l);
  } else {
    location = positionalLight(out, l, i, pWorld, worldFromView, bounds, modifiers, colour);
  }
  // A light with a radius: a disc of samples (n×n, n² ≈ its samples) turned to face each point
  // (orient), POV-Ray's nearest to a sphere light.
  const LightShadow ls = lightShadow(scene.lightShadows, i);
  if (anyShadows && ls.radius > 0.0f) {
    const int n = std::clamp(int(std::lround(std::sqrt(float(ls.samples)))), 2, 32);
    const float d = 2.0f * ls.radius;
    modifiers += fmt::format(
        "  area_light <{0}, 0, 0>, <0, {0}, 0>, {1}, {1} circular orient jitter\n", num(d), n);
  }
  line(out, "light_source {");
  line(out, fmt::format("  {}", vec(mirror(location))));
  line(out, fmt::format("  color {}", rgb(colour)));
  out += modifiers;
  line(out, "}");
}

// PovOptions::photons: emissive object oi as an area light, so that POV-Ray shoots photons from
// it: a rectangle of 3 × 3 jittered samples over the object's world bounding box (its two
// longest sides), at its centre, with the object's power E·A as POV-Ray's units want it — its
// colour C with fade_power 2 at fade_distance f gives C·2/(1 + (d/f)²) ≈ 2C·f²/d², the
// Lambertian emitter's E·A/(π d²) — and a spot of tightness 1 along its front normal for the
// emitter's cos θ.
void writeEmitterLight(std::string& out, const Scene& scene, std::size_t oi) {
  const Object& o = scene.objects[oi];
  const Mesh& mesh = *o.mesh;
  const glm::vec3 emission(o.front.emission());
  if (glm::dot(emission, glm::vec3(1.0f)) <= 0.0f) return;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  glm::vec3 normal(0.0f);
  double area = 0.0;
  const bool cw = scene.raster.frontFace == FrontFace::Clockwise;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      const glm::vec4 w = o.worldFromObject * glm::vec4(mesh.positions[mesh.indices[t + k]], 1.0f);
      p[k] = glm::vec3(w) / w.w;
      lo = glm::min(lo, p[k]), hi = glm::max(hi, p[k]);
    }
    const glm::vec3 c = glm::cross(p[1] - p[0], p[2] - p[0]) * (cw ? -0.5f : 0.5f);
    normal += c;
    area += double(glm::length(c));
  }
  if (!(area > 0.0) || glm::length(normal) == 0.0f) return;
  normal = glm::normalize(normal);
  const glm::vec3 centre = (lo + hi) * 0.5f, size = hi - lo;
  // The box's two longest sides.
  const int shortest = size.x <= size.y && size.x <= size.z ? 0 : size.y <= size.z ? 1 : 2;
  const int a = (shortest + 1) % 3, b = (shortest + 2) % 3;
  glm::vec3 axisA(0.0f), axisB(0.0f);
  axisA[a] = size[a], axisB[b] = size[b];
  const float fade = std::max(glm::length(size), 1e-6f) * 1e-3f;
  const glm::vec3 colour = emission * float(area / (2.0 * std::numbers::pi)) / (fade * fade);
  line(out,
       fmt::format("// object {}'s emission as an area light (photons shoot from lights)", oi));
  line(out, "light_source {");
  line(out, fmt::format("  {}", vec(mirror(centre))));
  line(out, fmt::format("  color {}", rgb(colour)));
  line(out,
       fmt::format("  area_light {}, {}, 3, 3 jitter", vec(mirror(axisA)), vec(mirror(axisB))));
  line(out, fmt::format("  spotlight radius 89.9 falloff 89.9 tightness 1 point_at {}",
                        vec(mirror(centre + normal))));
  line(out, fmt::format("  fade_distance {} fade_power 2", num(fade)));
  line(out, "  photons { refraction on reflection on }");
  line(out, "}");
}

// Normals: per vertex (Gouraud, Phong), the provoking (last) vertex's (flat) or the face
// normal (interpolated) for the whole triangle.
bool perFaceNormals(const Scene& scene) {
  return scene.shading == Shading::Flat || scene.shading == Shading::Interpolated;
}

void writeNormals(std::string& out, const Scene& scene, const Mesh& mesh, std::size_t triangles) {
  if (!perFaceNormals(scene)) {
    out += fmt::format("  normal_vectors {{ {}", mesh.normals.size());
    for (const glm::vec3& n : mesh.normals) out += ",\n    " + vec(mirror(n));
    out += "\n  }\n";
  } else {
    out += fmt::format("  normal_vectors {{ {}", triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
      const glm::vec3 n = scene.shading == Shading::Flat ? mesh.normals[mesh.indices[3 * t + 2]]
                                                         : faceNormal(mesh, t);
      out += ",\n    " + vec(mirror(n));
    }
    out += "\n  }\n";
  }
}

// The triangles' vertex indices, then (perVertex) their texture indices: the same.
void writeFaces(std::string& out, const Mesh& mesh, std::size_t triangles, bool perVertex) {
  out += fmt::format("  face_indices {{ {}", triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1],
                        c = mesh.indices[3 * t + 2];
    out += fmt::format(",\n    <{}, {}, {}>", a, b, c);
    if (perVertex) out += fmt::format(", {}, {}, {}", a, b, c);
  }
  out += "\n  }\n";
}

// Object oi as a mesh2 with its texture(s), interior and transform.
void writeObject(std::string& out, const Scene& scene, std::size_t oi, bool anyShadows,
                 const PovOptions& options) {
  const Object& o = scene.objects[oi];
  const Mesh& mesh = *o.mesh;
  const std::size_t triangles = mesh.indices.size() / 3;
  if (triangles == 0) return;
  if (glm::determinant(glm::mat3(o.worldFromObject)) == 0.0f) {
    line(out, fmt::format("// object {} \"{}\": a singular transform draws nothing; left out", oi,
                          commentText(o.name)));
    return;
  }
  line(out, "");
  line(out, fmt::format("// object {} \"{}\": {} triangles", oi, commentText(o.name), triangles));
  line(out, "mesh2 {");
  out += fmt::format("  vertex_vectors {{ {}", mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) out += ",\n    " + vec(mirror(p));
  out += "\n  }\n";
  writeNormals(out, scene, mesh, triangles);
  // Vertex colours matter only through colour material: one texture per vertex then, whose
  // lit results POV-Ray interpolates across each triangle.
  const bool perVertex = o.colorMaterial.enabled && mesh.colors.size() == mesh.positions.size();
  if (perVertex) {
    out += fmt::format("  texture_list {{ {}", mesh.colors.size());
    for (const glm::vec4& c : mesh.colors) {
      out += ",\n    " + povTexture(tracked(o.front, o.colorMaterial, c), o.optics);
    }
    out += "\n  }\n";
  }
  writeFaces(out, mesh, triangles, perVertex);
  // Refraction (and the Fresnel term's ior) needs an inside: a closed mesh's, found by a ray
  // along inside_vector.
  const bool refracts = transmits(o.optics) || (reflects(o.optics) && o.optics.fresnel);
  if (refracts) line(out, "  inside_vector <0, 0, 1>");
  if (perFaceNormals(scene)) {
    out += fmt::format("  normal_indices {{ {}", triangles);
    for (std::size_t t = 0; t < triangles; ++t) out += fmt::format(",\n    <{0}, {0}, {0}>", t);
    out += "\n  }\n";
  }
  if (!perVertex) {
    line(out, "  " + povTexture(tracked(o.front, o.colorMaterial, o.color), o.optics));
  }
  if (refracts) line(out, fmt::format("  interior {{ ior {} }}", num(o.optics.ior)));
  line(out, "  " + povMatrix(kMirror * o.worldFromObject * kMirror));
  // Without shadows no object casts one. (POV-Ray's `shadowless` lights are no substitute:
  // they lose their highlights, spot cone and fading.)
  if (!anyShadows || !o.castsShadows) line(out, "  no_shadow");
  if (options.photons && (transmits(o.optics) || reflects(o.optics))) {
    line(out, "  photons { target refraction on reflection on }");
  }
  if (options.photons && glm::dot(glm::vec3(o.front.emission()), glm::vec3(1.0f)) > 0.0f) {
    line(out, "  no_radiosity");  // its light is the area light's
  }
  line(out, "}");
}

}  // namespace

std::string povScene(const Scene& scene, const PovOptions& options) {
  validateScene(scene);
  const LightingState lighting = eyeLighting(scene);
  const glm::mat4 worldFromView = glm::inverse(scene.camera.viewFromWorld);
  const Bounds bounds = sceneBounds(scene);
  PovOptions settings = options;
  settings.radiosity = settings.radiosity || settings.photons;
  // The area lights of the emitters cast shadows, as the photon renderer's shadow rays.
  const bool anyShadows = shadowsOn(scene) || settings.photons;
  std::string out;
  writeHeader(out, scene);
  writeSettings(out, scene, lighting, settings);
  writeCamera(out, scene, worldFromView);
  for (std::size_t i = 0; i < lighting.lights.size(); ++i) {
    if (!lighting.lights[i].enabled()) continue;
    writeLight(out, scene, lighting.lights[i], i, worldFromView, bounds, anyShadows);
  }
  if (settings.photons) {
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) writeEmitterLight(out, scene, oi);
  }
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    writeObject(out, scene, oi, anyShadows, settings);
  }
  return out;
}

}  // namespace lightlab::codegen
