// Differential test of the lighting core against Mesa's fixed-function pipeline: random lighting
// states are given both to lightlab (LightingState + shade()) and to OSMesa through the OpenGL
// 1.x API; Mesa's lit vertex colours are read back as floats with feedback mode (GL_3D_COLOR).
// Replay a failure with LIGHTLAB_SEED=<seed printed in the failure>.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_precision.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_state.h"
#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"
#include "osmesa_context.h"

namespace lightlab {
namespace {

constexpr float kOrtho = 50.0f;  // projection half-extent: nothing is ever clipped
constexpr int kViewport = 64;
constexpr float kTolerance = 1e-4f;  // per channel, on [0,1] colours

std::uint64_t seedFromEnv(std::uint64_t fallback) {
  const char* s = std::getenv("LIGHTLAB_SEED");
  return s != nullptr ? std::strtoull(s, nullptr, 10) : fallback;
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  glm::vec3 unitVector() {
    for (;;) {
      const glm::vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const float l = glm::length(v);
      if (l > 0.1f && l <= 1.0f) return v / l;
    }
  }
  glm::vec3 inBox(float h) { return {uniform(-h, h), uniform(-h, h), uniform(-h, h)}; }
  // Mostly in [0,1]; sometimes negative or above 1 (legal inputs: OpenGL clamps only results).
  glm::vec4 color() {
    const float lo = chance(0.15) ? -0.3f : 0.0f;
    const float hi = chance(0.15) ? 1.5f : 1.0f;
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(0, 1)};
  }
  // Rotation · scale · translation, with non-uniform scales when asked.
  glm::mat4 modelview(bool nonUniform) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), inBox(2.0f));
    m = glm::rotate(m, uniform(0.0f, 6.2831853f), unitVector());
    const float s = uniform(0.5f, 2.0f);
    const glm::vec3 scale =
        nonUniform ? glm::vec3(uniform(0.5f, 2.0f), uniform(0.5f, 2.0f), uniform(0.5f, 2.0f))
                   : glm::vec3(s);
    return glm::scale(m, scale);
  }

 private:
  std::mt19937_64 rng_;
};

// The parts of the state that select Mesa's generated vertex program; kept for several
// parameter draws so that Mesa compiles each program once.
enum class LightKind { Off, Directional, Point, Spot, DirectionalSpot };
struct Config {
  std::array<LightKind, 8> kinds{};
  std::array<bool, 8> attenuated{};  // attenuation other than (1, 0, 0)
  bool localViewer = false, twoSide = false, separateSpecular = false;
  bool colorMaterial = false;
  Face cmFace = Face::FrontAndBack;
  ColorMaterialMode cmMode = ColorMaterialMode::AmbientAndDiffuse;
  bool normalize = false, rescale = false, nonUniform = false;
};

Config randomConfig(Random& r) {
  Config c;
  const int count = r.integer(1, 8);
  for (int i = 0; i < 8; ++i) c.kinds[i] = LightKind::Off;
  for (int n = 0; n < count; ++n) c.kinds[r.integer(0, 7)] = LightKind(r.integer(1, 4));
  for (bool& a : c.attenuated) a = r.chance(0.7);
  c.localViewer = r.chance(0.5);
  c.twoSide = r.chance(0.5);
  c.separateSpecular = r.chance(0.3);
  c.colorMaterial = r.chance(0.4);
  c.cmFace = Face(r.integer(0, 2));
  c.cmMode = ColorMaterialMode(r.integer(0, 4));
  c.normalize = r.chance(0.4);
  c.rescale = r.chance(0.4);
  c.nonUniform = r.chance(0.5);
  return c;
}

using testing::glFace;
using testing::glMode;

struct Vertex {
  glm::vec3 pObject, nObject;
  glm::vec4 color;
};

// One random draw: the state is built in lightlab and, call for call, in OpenGL.
struct Case {
  LightingState state;
  glm::mat4 drawModelview{1.0f};
  std::vector<Vertex> vertices;  // triangles
};

Material randomMaterial(Random& r) {
  Material m;
  m.setAmbient(r.color());
  m.setDiffuse(r.color());
  m.setSpecular(r.color());
  m.setEmission(r.chance(0.5) ? r.color() * 0.3f : glm::vec4(0, 0, 0, 1));
  m.setShininess(r.chance(0.04) ? 0.0f : r.uniform(0.0f, 128.0f));
  return m;
}

Case makeCase(const Config& cfg, Random& r) {
  Case c;
  LightingState& s = c.state;
  // While colour material is on, glMaterial does not change the tracked parameters (they follow
  // glColor): switch it off before the materials are set, on again after.
  glDisable(GL_COLOR_MATERIAL);
  glMatrixMode(GL_MODELVIEW);
  for (int i = 0; i < 8; ++i) {
    const GLenum id = GLenum(GL_LIGHT0 + i);
    Light& l = s.lights[std::size_t(i)];
    const LightKind kind = cfg.kinds[std::size_t(i)];
    // Colours, attenuation and spot parameters: set through lightlab's setters, then the same
    // values through glLight.
    l.setAmbient(r.chance(0.5) ? r.color() * 0.5f : glm::vec4(0, 0, 0, 1));
    l.setDiffuse(r.color());
    l.setSpecular(r.color());
    const bool attenuated = cfg.attenuated[std::size_t(i)];
    l.setConstantAttenuation(attenuated ? r.uniform(0.2f, 2.0f) : 1.0f);
    l.setLinearAttenuation(attenuated ? r.uniform(0.0f, 0.5f) : 0.0f);
    l.setQuadraticAttenuation(attenuated ? r.uniform(0.0f, 0.1f) : 0.0f);
    const bool spot = kind == LightKind::Spot || kind == LightKind::DirectionalSpot;
    l.setSpotCutoff(spot ? r.uniform(5.0f, 90.0f) : 180.0f);
    l.setSpotExponent(spot ? (r.chance(0.2) ? 0.0f : r.uniform(0.0f, 128.0f)) : 0.0f);
    l.setEnabled(kind != LightKind::Off);

    // Position and spot direction, given under a modelview of their own (a light set under one
    // modelview and used under another), with homogeneous w other than 0 and 1 at times.
    const bool directional = kind == LightKind::Directional || kind == LightKind::DirectionalSpot;
    const float w = directional ? 0.0f : (r.chance(0.5) ? 1.0f : r.uniform(0.3f, 3.0f));
    const glm::vec4 p(directional ? r.unitVector() * r.uniform(0.5f, 3.0f) : r.inBox(5.0f) * w, w);
    const glm::vec3 dir = r.unitVector() * r.uniform(0.5f, 2.0f);
    const glm::mat4 lightModelview = r.chance(0.3) ? glm::mat4(1.0f) : r.modelview(cfg.nonUniform);
    l.setPosition(p, lightModelview);
    l.setSpotDirection(dir, lightModelview);

    glLoadMatrixf(glm::value_ptr(lightModelview));
    testing::setLight(id, l, p, dir);
  }

  s.front = randomMaterial(r);
  s.back = randomMaterial(r);
  testing::setMaterial(GL_FRONT, s.front);
  testing::setMaterial(GL_BACK, s.back);

  s.model.setAmbient(r.color() * 0.5f);
  s.model.localViewer = cfg.localViewer;
  s.model.twoSide = cfg.twoSide;
  s.model.colorControl =
      cfg.separateSpecular ? ColorControl::SeparateSpecularColor : ColorControl::SingleColor;
  testing::setLightModel(s.model);

  s.colorMaterial = {cfg.colorMaterial, cfg.cmFace, cfg.cmMode};
  glColorMaterial(glFace(cfg.cmFace), glMode(cfg.cmMode));
  if (cfg.colorMaterial)
    glEnable(GL_COLOR_MATERIAL);
  else
    glDisable(GL_COLOR_MATERIAL);
  if (cfg.normalize)
    glEnable(GL_NORMALIZE);
  else
    glDisable(GL_NORMALIZE);
  if (cfg.rescale)
    glEnable(GL_RESCALE_NORMAL);
  else
    glDisable(GL_RESCALE_NORMAL);

  c.drawModelview = r.modelview(cfg.nonUniform);
  for (int t = 0; t < 4 * 3; ++t) {
    c.vertices.push_back({r.inBox(3.0f), r.unitVector() * r.uniform(0.5f, 2.0f), r.color()});
  }
  return c;
}

struct FeedbackVertex {
  glm::vec3 window;
  glm::vec4 color;
};

// Draws the case's triangles in feedback mode; returns each polygon's vertices.
std::vector<std::vector<FeedbackVertex>> drawFeedback(const Case& c) {
  std::vector<GLfloat> buffer(4096);
  glFeedbackBuffer(GLsizei(buffer.size()), GL_3D_COLOR, buffer.data());
  glRenderMode(GL_FEEDBACK);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(c.drawModelview));
  glBegin(GL_TRIANGLES);
  for (const Vertex& v : c.vertices) {
    glColor4fv(glm::value_ptr(v.color));
    glNormal3fv(glm::value_ptr(v.nObject));
    glVertex3fv(glm::value_ptr(v.pObject));
  }
  glEnd();
  const GLint n = glRenderMode(GL_RENDER);
  std::vector<std::vector<FeedbackVertex>> polygons;
  for (GLint i = 0; i < n;) {
    const auto token = GLint(buffer[std::size_t(i++)]);
    if (token != GL_POLYGON_TOKEN) {
      ADD_FAILURE() << "unexpected feedback token " << token;
      break;
    }
    const auto count = GLint(buffer[std::size_t(i++)]);
    std::vector<FeedbackVertex> poly;
    for (GLint k = 0; k < count; ++k, i += 7) {
      const float* f = &buffer[std::size_t(i)];
      poly.push_back({{f[0], f[1], f[2]}, {f[3], f[4], f[5], f[6]}});
    }
    polygons.push_back(poly);
  }
  return polygons;
}

// Each vertex drawn as a one-pixel point at pixel (k, 0): the framebuffer holds the colour sum
// primary + secondary (GL 2.1 §3.9), which is how the secondary colour is checked (feedback
// returns the primary colour only). The projection, which lighting never sees, is chosen per
// vertex to move its eye position onto that pixel's centre.
std::vector<glm::u8vec4> drawPoints(const Case& c, const testing::OsMesaContext& context) {
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(c.drawModelview));
  const glm::mat4 ortho = glm::ortho(-kOrtho, kOrtho, -kOrtho, kOrtho, -kOrtho, kOrtho);
  for (std::size_t k = 0; k < c.vertices.size(); ++k) {
    const Vertex& v = c.vertices[k];
    const glm::vec4 clip = ortho * c.drawModelview * glm::vec4(v.pObject, 1.0f);
    const glm::vec2 target((float(k) + 0.5f) / (0.5f * kViewport) - 1.0f,
                           0.5f / (0.5f * kViewport) - 1.0f);
    const glm::mat4 shift =
        glm::translate(glm::mat4(1.0f), glm::vec3(target - glm::vec2(clip) / clip.w, 0.0f));
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(shift * ortho));
    glBegin(GL_POINTS);
    glColor4fv(glm::value_ptr(v.color));
    glNormal3fv(glm::value_ptr(v.nObject));
    glVertex3fv(glm::value_ptr(v.pObject));
    glEnd();
  }
  glFinish();
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(ortho));
  std::vector<glm::u8vec4> out(c.vertices.size());
  const unsigned char* row = context.pixels().data();  // bottom row first
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = glm::u8vec4(row[4 * k], row[4 * k + 1], row[4 * k + 2], row[4 * k + 3]);
  }
  return out;
}

glm::vec3 toWindow(const glm::vec3& pEye) {
  const glm::vec3 ndc(pEye.x / kOrtho, pEye.y / kOrtho, -pEye.z / kOrtho);
  return {(ndc.x + 1.0f) * 0.5f * kViewport, (ndc.y + 1.0f) * 0.5f * kViewport,
          (ndc.z + 1.0f) * 0.5f};
}

std::string debugLights(const LightingState& s, const glm::vec3& p, const glm::vec3& n) {
  std::string out;
  const ShadeBreakdown b = explainShade(s, p, n);
  for (const LightContribution& c : b.front.lights) {
    const Light& l = s.lights[c.index];
    out += " [L" + std::to_string(c.index) + " att " + std::to_string(c.attenuation) + " spot " +
           std::to_string(c.spot) + " exp " + std::to_string(l.spotExponent()) + " cut " +
           std::to_string(l.spotCutoff()) + " nl " + std::to_string(c.nDotL) + " d " +
           std::to_string(c.distance) + " k " + std::to_string(l.constantAttenuation()) + "," +
           std::to_string(l.linearAttenuation()) + "," + std::to_string(l.quadraticAttenuation()) +
           "]";
  }
  out += " sh " + std::to_string(s.front.shininess());
  return out;
}

glm::vec3 vpHalf(const LightingState& s, const Light& l, const glm::vec3& p) {
  const glm::vec4 lp = l.position();
  const glm::vec3 vp =
      l.isDirectional() ? glm::normalize(glm::vec3(lp)) : glm::normalize(glm::vec3(lp) / lp.w - p);
  const glm::vec3 eye = s.model.localViewer ? glm::normalize(-p) : glm::vec3(0, 0, 1);
  return glm::normalize(vp + eye);
}

// Cases where OpenGL leaves the result undefined or Mesa deviates from the spec, and where
// float noise in a discontinuous factor decides the answer; excluded from the comparison.
const char* exclusionReason(const LightingState& s, const glm::vec3& p, const glm::vec3& n,
                            bool backFacing) {
  const glm::vec3 nSide = backFacing && s.model.twoSide ? -n : n;
  const Material& m = backFacing && s.model.twoSide ? s.back : s.front;
  // Mesa's "shininess is zero" program (front 0, and back 0 under two-side) evaluates LIT on
  // (n·L, n·L, n·L, n·L) for attenuated or spot lights: a specular factor of (n·L)^(n·L)
  // instead of 1. Mesa 22.3 main/ffvertex_prog.c, build_lighting().
  const bool mesaShininessZero =
      s.front.shininess() == 0.0f && (!s.model.twoSide || s.back.shininess() == 0.0f);
  // glColorMaterial(GL_BACK, …) with per-vertex colours: Mesa 22.3 lights back faces with a
  // stale back material.
  if (backFacing && s.model.twoSide && s.colorMaterial.enabled &&
      s.colorMaterial.face == Face::Back) {
    return "Mesa colour material GL_BACK";
  }
  for (const Light& l : s.lights) {
    if (!l.enabled()) continue;
    const bool mesaAttenuated =
        l.isSpot() ||
        (!l.isDirectional() && (l.constantAttenuation() != 1.0f || l.linearAttenuation() != 0.0f ||
                                l.quadraticAttenuation() != 0.0f));
    if (mesaShininessZero && mesaAttenuated) return "Mesa shininess-zero LIT";
    // An unnormalized normal can make (n·ĥ)^s overflow: Mesa then computes 0·∞ = NaN for a
    // light outside its cone and clamps NaN to 1; lightlab drops the light (see shade.cpp).
    if (!std::isfinite(std::pow(std::abs(glm::dot(nSide, vpHalf(s, l, p))), m.shininess()))) {
      return "specular overflow";
    }
    const glm::vec4 lp = l.position();
    const glm::vec3 vp = l.isDirectional() ? glm::normalize(glm::vec3(lp))
                                           : glm::normalize(glm::vec3(lp) / lp.w - p);
    // The spot-cone boundary: the spec includes it (≥), Mesa excludes it (>).
    if (l.isSpot() &&
        std::abs(glm::dot(-vp, glm::normalize(l.spotDirection())) - l.cosSpotCutoff()) < 1e-4f) {
      return "spot-cone boundary";
    }
    const float nl = glm::dot(nSide, vp);
    // f_i switches the specular term on at n·L = 0: float noise decides there.
    if (std::abs(nl) < 1e-4f) return "n.L near 0";
    if (nl > 0.0f && m.shininess() == 0.0f) {
      const glm::vec3 eye = s.model.localViewer ? glm::normalize(-p) : glm::vec3(0, 0, 1);
      // 0^0 at shininess 0: the spec's limit is 1, llvmpipe's general pow path gives 0.
      if (glm::dot(nSide, glm::normalize(vp + eye)) <= 1e-4f) return "0^0 (shininess 0)";
    }
  }
  return nullptr;
}

TEST(MesaLighting, FeedbackColorsMatchShadeOnRandomStates) {
  testing::OsMesaContext context(kViewport, kViewport);
  glViewport(0, 0, kViewport, kViewport);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-kOrtho, kOrtho, -kOrtho, kOrtho, -kOrtho, kOrtho);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);

  const std::uint64_t seed = seedFromEnv(20261213);
  Random r(seed);
  const char* configsEnv = std::getenv("LIGHTLAB_MESA_CONFIGS");
  const int kConfigs = configsEnv != nullptr ? std::atoi(configsEnv) : 120;
  const char* drawsEnv = std::getenv("LIGHTLAB_MESA_DRAWS");
  const int kDrawsPerConfig = drawsEnv != nullptr ? std::atoi(drawsEnv) : 100;
  int compared = 0, comparedPixels = 0, excluded = 0, failures = 0;
  std::map<std::string, int> exclusions;
  float maxError = 0.0f;
  for (int ci = 0; ci < kConfigs; ++ci) {
    const Config cfg = randomConfig(r);
    for (int di = 0; di < kDrawsPerConfig; ++di) {
      const Case c = makeCase(cfg, r);
      const NormalTransform nt = makeNormalTransform(c.drawModelview, cfg.normalize, cfg.rescale);
      auto check = [&](const ShadeResult&, const glm::vec4& expected, const glm::vec4& mesa,
                       const char* what, const glm::vec3& pEye, const glm::vec3& nEye) {
        const glm::vec4 d = glm::abs(expected - mesa);
        const float err = std::max({d.r, d.g, d.b, d.a});
        maxError = std::max(maxError, err);
        ++compared;
        if (err > kTolerance && ++failures <= 10) {
          ADD_FAILURE() << "seed " << seed << " config " << ci << " draw " << di << " " << what
                        << ": lightlab (" << expected.r << ", " << expected.g << ", " << expected.b
                        << ", " << expected.a << ") vs Mesa (" << mesa.r << ", " << mesa.g << ", "
                        << mesa.b << ", " << mesa.a << ") local_viewer " << cfg.localViewer
                        << " two_side " << cfg.twoSide << " separate " << cfg.separateSpecular
                        << " color_material " << cfg.colorMaterial << " face " << int(cfg.cmFace)
                        << " mode " << int(cfg.cmMode) << " normalize " << cfg.normalize
                        << " rescale " << cfg.rescale << debugLights(c.state, pEye, nEye);
        }
      };
      const auto polygons = drawFeedback(c);
      ASSERT_EQ(polygons.size(), c.vertices.size() / 3) << "seed " << seed;
      for (std::size_t t = 0; t < polygons.size(); ++t) {
        const auto& poly = polygons[t];
        ASSERT_EQ(poly.size(), 3u);
        const float area =
            (poly[1].window.x - poly[0].window.x) * (poly[2].window.y - poly[0].window.y) -
            (poly[2].window.x - poly[0].window.x) * (poly[1].window.y - poly[0].window.y);
        const bool backFacing = area < 0.0f;  // glFrontFace(GL_CCW)
        for (const FeedbackVertex& fv : poly) {
          // Match the feedback vertex to ours by window position (Mesa may rotate the order).
          std::size_t best = 0;
          float bestDist = 1e30f;
          for (std::size_t k = 0; k < 3; ++k) {
            const glm::vec3 pEye =
                glm::vec3(c.drawModelview * glm::vec4(c.vertices[3 * t + k].pObject, 1.0f));
            const float d = glm::length(toWindow(pEye) - fv.window);
            if (d < bestDist) bestDist = d, best = 3 * t + k;
          }
          const Vertex& v = c.vertices[best];
          const glm::vec3 pEye = glm::vec3(c.drawModelview * glm::vec4(v.pObject, 1.0f));
          const glm::vec3 nEye = transformNormal(nt, v.nObject);
          const char* reason = std::abs(area) < 1e-3f
                                   ? "degenerate triangle"
                                   : exclusionReason(c.state, pEye, nEye, backFacing);
          if (reason != nullptr) {
            ++excluded;
            ++exclusions[reason];
            continue;
          }
          const ShadeResult ours = shade(c.state, pEye, nEye, v.color);
          check(ours, backFacing ? ours.back.primary : ours.front.primary, fv.color,
                backFacing ? "back-facing primary" : "front-facing primary", pEye, nEye);
        }
      }
      // The colour sum, in 8 bits: llvmpipe rounds to nearest when storing; allow 1 step for
      // float noise at the rounding boundary.
      if (di % 4 != 0) continue;  // a quarter of the draws: points are slow to draw one by one
      const auto pixels = drawPoints(c, context);
      for (std::size_t k = 0; k < c.vertices.size(); ++k) {
        const Vertex& v = c.vertices[k];
        const glm::vec3 pEye = glm::vec3(c.drawModelview * glm::vec4(v.pObject, 1.0f));
        const glm::vec3 nEye = transformNormal(nt, v.nObject);
        if (const char* reason = exclusionReason(c.state, pEye, nEye, false)) {
          ++excluded;
          ++exclusions[reason];
          continue;
        }
        const ShadeResult ours = shade(c.state, pEye, nEye, v.color);
        const glm::vec4 sum = glm::clamp(
            ours.front.primary + glm::vec4(glm::vec3(ours.front.secondary), 0.0f), 0.0f, 1.0f);
        const glm::vec4 expected = glm::round(sum * 255.0f);
        const glm::vec4 mesa(pixels[k]);
        const glm::vec4 d = glm::abs(expected - mesa);
        ++comparedPixels;
        if (std::max({d.r, d.g, d.b, d.a}) > 1.0f && ++failures <= 10) {
          ADD_FAILURE() << "seed " << seed << " config " << ci << " draw " << di
                        << " point colour sum (8 bit): lightlab " << expected.r << " " << expected.g
                        << " " << expected.b << " " << expected.a << " vs Mesa " << mesa.r << " "
                        << mesa.g << " " << mesa.b << " " << mesa.a << " separate "
                        << cfg.separateSpecular;
        }
      }
    }
  }
  std::printf(
      "compared %d feedback colours (max error %.3g) and %d point pixels; excluded %d;"
      " failures %d\n",
      compared, double(maxError), comparedPixels, excluded, failures);
  for (const auto& [reason, count] : exclusions)
    std::printf("  excluded: %s: %d\n", reason.c_str(), count);
  EXPECT_EQ(failures, 0);
  EXPECT_GE(kConfigs * kDrawsPerConfig, 10000) << "fewer random states than the test promises";
  EXPECT_LT(excluded, compared / 10) << "exclusions must stay rare";
}

}  // namespace
}  // namespace lightlab
