// The generated GLSL lighting code equals shade(): random lighting states (seeded; replay one
// with LIGHTLAB_SEED=<seed>) evaluated by the probe program (glsl.h) at many random eye-space
// points, captured with transform feedback as floats, against lighting/shade.cpp. The probe
// includes exactly the lightingFunctions() text every renderer program includes.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "gpu_test_support.h"
#include "lightlab/gpu/glsl.h"
#include "lightlab/gpu/renderer.h"
#include "lightlab/gpu/uniforms.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::gpu {
namespace {

std::uint32_t seedFromEnvironment() {
  if (const char* s = std::getenv("LIGHTLAB_SEED"))
    return std::uint32_t(std::strtoul(s, nullptr, 10));
  return 20261213u;
}

struct Sample {
  glm::vec3 p, n;
  glm::vec4 color;
};

struct Draw {
  std::mt19937 rng;
  float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  bool coin(double p = 0.5) { return std::bernoulli_distribution(p)(rng); }
  glm::vec3 vec3(float a, float b) { return {uniform(a, b), uniform(a, b), uniform(a, b)}; }
  glm::vec4 color(float lo = -0.2f, float hi = 1.2f) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(0.0f, 1.0f)};
  }
  glm::vec3 unit() {
    for (;;) {
      const glm::vec3 v = vec3(-1.0f, 1.0f);
      const float l = glm::length(v);
      if (l > 0.1f && l <= 1.0f) return v / l;
    }
  }
};

// A random state: 1–12 lights of every kind (directional, point, spot, directional spot),
// attenuation, negative and > 1 colours, both materials, colour material, light-model switches.
LightingState randomState(Draw& d, LightingVariant& variant) {
  LightingState s(std::size_t(d.integer(1, 12)));
  for (Light& l : s.lights) {
    l.setEnabled(d.coin(0.85));
    l.setAmbient(d.color(-0.1f, 0.3f));
    l.setDiffuse(d.color(-0.1f, 1.0f));
    l.setSpecular(d.color(0.0f, 1.0f));
    const bool directional = d.coin(0.4);
    const glm::vec3 p = d.vec3(-3.0f, 3.0f);
    l.setPosition(directional ? glm::vec4(p, 0.0f)
                              : glm::vec4(p, d.coin(0.8) ? 1.0f : d.uniform(0.5f, 2.0f)));
    if (!directional) {
      l.setConstantAttenuation(d.uniform(0.2f, 1.5f));
      l.setLinearAttenuation(d.coin() ? d.uniform(0.0f, 0.5f) : 0.0f);
      l.setQuadraticAttenuation(d.coin() ? d.uniform(0.0f, 0.3f) : 0.0f);
    }
    if (d.coin(0.4)) {
      l.setSpotDirection(d.vec3(-1.0f, 1.0f));
      l.setSpotCutoff(d.uniform(5.0f, 90.0f));
      l.setSpotExponent(d.coin() ? d.uniform(0.0f, 128.0f) : 0.0f);
    }
  }
  for (Material* m : {&s.front, &s.back}) {
    m->setAmbient(d.color());
    m->setDiffuse(d.color());
    m->setSpecular(d.color(0.0f, 1.0f));
    m->setEmission(d.coin() ? d.color(-0.1f, 0.3f) : glm::vec4(0, 0, 0, 1));
    m->setShininess(d.coin(0.1) ? 0.0f : d.uniform(1.0f, 128.0f));
  }
  s.model.setAmbient(d.color(0.0f, 0.4f));
  s.model.localViewer = d.coin();
  s.model.twoSide = d.coin();
  s.model.colorControl = d.coin() ? ColorControl::SeparateSpecularColor : ColorControl::SingleColor;
  s.colorMaterial.enabled = d.coin(0.4);
  s.colorMaterial.face = Face(d.integer(0, 2));
  s.colorMaterial.mode = ColorMaterialMode(d.integer(0, 4));
  variant = d.coin(0.7) ? LightingVariant::OpenGL : LightingVariant::Textbook;
  return s;
}

// Points where shade() is discontinuous, so that a rounding difference flips a branch: on a
// spot cone's boundary, and where n·VP crosses 0 (the specular factor switches on).
bool nearADiscontinuity(const LightingState& s, const Sample& x) {
  for (const Light& l : s.lights) {
    if (!l.enabled()) continue;
    const glm::vec4& lp = l.position();
    const glm::vec3 vp =
        lp.w == 0.0f ? glm::normalize(glm::vec3(lp)) : glm::normalize(glm::vec3(lp) / lp.w - x.p);
    const float nl = glm::dot(x.n, vp);
    if (std::abs(nl) < 1e-3f * std::max(glm::length(x.n), 1.0f)) return true;
    if (l.isSpot()) {
      const float c = glm::dot(-vp, glm::normalize(l.spotDirection()));
      if (std::abs(c - l.cosSpotCutoff()) < 1e-4f) return true;
    }
  }
  return false;
}

struct Probe {
  GLuint program = 0, vao = 0, input = 0, feedback = 0, ubo[3] = {0, 0, 0};
};

// Evaluates `probe` (of `key`) at every sample: `floats` per sample, the captured varyings in
// order; `visibility` (when not empty, one per sample) feeds input location 3.
std::vector<float> evaluateProbe(const ShaderSource& probe, const char* const* varyings,
                                 int varyingCount, std::size_t floats, const ShaderKey& key,
                                 const LightingState& s, const std::vector<Sample>& samples,
                                 const std::vector<glm::vec4>& visibility = {}) {
  Probe pr;
  pr.program = compileProgram(probe, describe(key), varyings, varyingCount);
  glGenVertexArrays(1, &pr.vao);
  glBindVertexArray(pr.vao);
  glGenBuffers(1, &pr.input);
  glBindBuffer(GL_ARRAY_BUFFER, pr.input);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(samples.size() * sizeof(Sample)), samples.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Sample), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Sample),
                        reinterpret_cast<const void*>(offsetof(Sample, n)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Sample),
                        reinterpret_cast<const void*>(offsetof(Sample, color)));
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
  GLuint visibilityBuffer = 0;
  if (!visibility.empty()) {
    glGenBuffers(1, &visibilityBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, visibilityBuffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(visibility.size() * sizeof(glm::vec4)),
                 visibility.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(3);
  }

  glGenBuffers(3, pr.ubo);
  const std::vector<LightStd140> lights = packEnabledLights(s);
  const MaterialsStd140 materials = packMaterials(s.front, s.back);
  const LightModelStd140 model = packLightModel(s.model);
  auto upload = [](GLuint ubo, GLuint binding, const void* data, std::size_t bytes) {
    glBindBuffer(GL_UNIFORM_BUFFER, ubo);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(std::max<std::size_t>(bytes, 16)), nullptr,
                 GL_STATIC_DRAW);
    if (bytes > 0) glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(bytes), data);
    glBindBufferBase(GL_UNIFORM_BUFFER, binding, ubo);
  };
  upload(pr.ubo[0], kLightsBinding, lights.data(), lights.size() * sizeof(LightStd140));
  upload(pr.ubo[1], kMaterialsBinding, &materials, sizeof materials);
  upload(pr.ubo[2], kLightModelBinding, &model, sizeof model);

  const std::size_t bytes = samples.size() * floats * sizeof(float);
  glGenBuffers(1, &pr.feedback);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, pr.feedback);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(bytes), nullptr, GL_STREAM_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, pr.feedback);
  // Drawing needs a complete framebuffer even with rasterization off (a surfaceless context's
  // default framebuffer is incomplete).
  GLuint fbo = 0, rb = 0;
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  glUseProgram(pr.program);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, GLsizei(samples.size()));
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<float> out(samples.size() * floats);
  const void* mapped =
      glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(bytes), GL_MAP_READ_BIT);
  if (mapped != nullptr) std::memcpy(out.data(), mapped, bytes);
  glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
  EXPECT_NE(mapped, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &rb);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &pr.vao);
  glDeleteBuffers(1, &pr.input);
  if (visibilityBuffer != 0) glDeleteBuffers(1, &visibilityBuffer);
  glDeleteBuffers(1, &pr.feedback);
  glDeleteBuffers(3, pr.ubo);
  glDeleteProgram(pr.program);
  return out;
}

// The lighting probe of `key`: 4 vec4 per sample (front primary, front secondary, back primary,
// back secondary).
std::vector<glm::vec4> evaluateOnGpu(const ShaderKey& key, const LightingState& s,
                                     const std::vector<Sample>& samples,
                                     const std::vector<glm::vec4>& visibility = {}) {
  const std::vector<float> f = evaluateProbe(generateLightingProbe(key, GlslDialect::Gl330Core),
                                             kProbeVaryings, 4, 16, key, s, samples, visibility);
  std::vector<glm::vec4> out(samples.size() * 4);
  std::memcpy(out.data(), f.data(), f.size() * sizeof(float));
  return out;
}

TEST(GlslEqualsShade, RandomStatesAtRandomPoints) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  const std::uint32_t seed = seedFromEnvironment();
  constexpr int kStates = 60, kPoints = 500;
  // 1e-4 absolute per channel (colours in [0, 1]): llvmpipe's pow, rsqrt and rcp differ from
  // glibc's in the last bits; steep highlights ((n·ĥ)^128) amplify that relative error.
  constexpr float kTolerance = 1e-4f;
  float worst = 0.0f;
  long compared = 0, excluded = 0, over = 0;
  for (int k = 0; k < kStates; ++k) {
    std::seed_seq seq{seed, std::uint32_t(k)};
    Draw d{std::mt19937(seq)};
    LightingVariant variant = LightingVariant::OpenGL;
    const LightingState s = randomState(d, variant);
    Scene scene;
    scene.lighting = s;
    scene.variant = variant;
    Object object;
    object.colorMaterial = s.colorMaterial;
    ShaderKey key = makeShaderKey(scene, object);
    std::vector<Sample> samples;
    for (int i = 0; i < kPoints; ++i) {
      Sample x;
      x.p = d.vec3(-2.0f, 2.0f) - glm::vec3(0, 0, 2.0f);
      x.n = d.unit() * (d.coin(0.7) ? 1.0f : d.uniform(0.3f, 2.0f));  // unnormalized too
      x.color = d.color();
      samples.push_back(x);
    }
    const std::vector<glm::vec4> gpu = evaluateOnGpu(key, s, samples);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (nearADiscontinuity(s, samples[i])) {
        ++excluded;
        continue;
      }
      const ShadeResult r = shade(s, samples[i].p, samples[i].n, samples[i].color, variant);
      const glm::vec4 cpu[4] = {r.front.primary, r.front.secondary, r.back.primary,
                                r.back.secondary};
      float err = 0.0f;
      for (int j = 0; j < 4; ++j) {
        const glm::vec4 diff = glm::abs(gpu[i * 4 + std::size_t(j)] - cpu[j]);
        err = std::max({err, diff.x, diff.y, diff.z, diff.w});
      }
      ++compared;
      worst = std::max(worst, err);
      if (!(err <= kTolerance)) {
        if (++over <= 5) {
          ADD_FAILURE() << "LIGHTLAB_SEED=" << seed << " state " << k << " (" << describe(key)
                        << ") sample " << i << ": error " << err;
        }
      }
    }
  }
  std::printf(
      "GLSL vs shade(): %ld colours x 4 compared, %ld near a discontinuity excluded, "
      "max abs error %.3g (tolerance %.0e), seed %u\n",
      compared, excluded, double(worst), double(kTolerance), seed);
  EXPECT_EQ(over, 0);
  EXPECT_LT(excluded * 20, compared);  // the exclusions stay a small share
}

// Shadow maps, Phong: each light's visibility multiplies its terms as shade()'s LightVisibility
// does (random masks of lights with maps, visibilities 0, 1 and between, "scales ambient").
TEST(GlslEqualsShade, WithEachLightsVisibility) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  const std::uint32_t seed = seedFromEnvironment();
  constexpr int kStates = 40, kPoints = 300;
  constexpr float kTolerance = 1e-4f;
  float worst = 0.0f;
  long compared = 0, over = 0;
  for (int k = 0; k < kStates; ++k) {
    std::seed_seq seq{seed, std::uint32_t(k), 7u};
    Draw d{std::mt19937(seq)};
    LightingVariant variant = LightingVariant::OpenGL;
    const LightingState s = randomState(d, variant);
    Scene scene;
    scene.lighting = s;
    scene.variant = variant;
    scene.shading = Shading::Phong;
    scene.shadows.scalesAmbient = d.coin();
    scene.lightShadows.resize(s.lights.size());
    for (LightShadow& l : scene.lightShadows) {
      l.mode = d.coin(0.6) ? ShadowMode::Map : ShadowMode::Off;
    }
    Object object;
    object.colorMaterial = s.colorMaterial;
    const ShaderKey key = makeShaderKey(scene, object);
    if (key.shadowLights == 0) continue;
    std::vector<Sample> samples;
    std::vector<glm::vec4> visibility;
    for (int i = 0; i < kPoints; ++i) {
      Sample x;
      x.p = d.vec3(-2.0f, 2.0f) - glm::vec3(0, 0, 2.0f);
      x.n = d.unit();
      x.color = d.color();
      samples.push_back(x);
      auto one = [&] { return d.coin(0.3) ? 0.0f : d.coin(0.3) ? 1.0f : d.uniform(0.0f, 1.0f); };
      visibility.push_back({one(), one(), one(), one()});
    }
    const std::vector<glm::vec4> gpu = evaluateOnGpu(key, s, samples, visibility);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (nearADiscontinuity(s, samples[i])) continue;
      // The first four lights with maps take the sample's visibilities, as the probe does.
      std::vector<float> perLight(s.lights.size(), 1.0f);
      int e = 0, m = 0;
      for (std::size_t l = 0; l < s.lights.size(); ++l) {
        if (!s.lights[l].enabled()) continue;
        if ((key.shadowLights >> e) & 1u) {
          if (m < 4) perLight[l] = visibility[i][m];
          ++m;
        }
        ++e;
      }
      const ShadeResult r = shade(s, samples[i].p, samples[i].n, samples[i].color, variant,
                                  {perLight, scene.shadows.scalesAmbient});
      const glm::vec4 cpu[4] = {r.front.primary, r.front.secondary, r.back.primary,
                                r.back.secondary};
      float err = 0.0f;
      for (int j = 0; j < 4; ++j) {
        const glm::vec4 diff = glm::abs(gpu[i * 4 + std::size_t(j)] - cpu[j]);
        err = std::max({err, diff.x, diff.y, diff.z, diff.w});
      }
      ++compared;
      worst = std::max(worst, err);
      if (!(err <= kTolerance) && ++over <= 5) {
        ADD_FAILURE() << "LIGHTLAB_SEED=" << seed << " state " << k << " (" << describe(key)
                      << ") sample " << i << ": error " << err;
      }
    }
  }
  std::printf("GLSL vs shade() with visibility: %ld colours x 4, max abs error %.3g\n", compared,
              double(worst));
  EXPECT_EQ(over, 0);
  EXPECT_GT(compared, 1000);
}

// Shadow maps, the per-vertex models: the vertex stage's shares equal shadeShares()'s (the lights
// without maps folded into the base), random states and masks.
TEST(GlslEqualsShade, SharesEqualShadeShares) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  const std::uint32_t seed = seedFromEnvironment();
  constexpr int kStates = 40, kPoints = 300;
  float worst = 0.0f;
  long compared = 0, over = 0;
  for (int k = 0; k < kStates; ++k) {
    std::seed_seq seq{seed, std::uint32_t(k), 11u};
    Draw d{std::mt19937(seq)};
    LightingVariant variant = LightingVariant::OpenGL;
    const LightingState s = randomState(d, variant);
    Scene scene;
    scene.lighting = s;
    scene.variant = variant;
    scene.shading = d.coin() ? Shading::Gouraud : Shading::Flat;
    scene.shadows.scalesAmbient = d.coin();
    scene.lightShadows.resize(s.lights.size());
    for (LightShadow& l : scene.lightShadows) {
      l.mode = d.coin(0.6) ? ShadowMode::Map : ShadowMode::Off;
    }
    Object object;
    object.colorMaterial = s.colorMaterial;
    const ShaderKey key = makeShaderKey(scene, object);
    if (key.shadowLights == 0) continue;
    std::vector<Sample> samples;
    for (int i = 0; i < kPoints; ++i) {
      Sample x;
      x.p = d.vec3(-2.0f, 2.0f) - glm::vec3(0, 0, 2.0f);
      x.n = d.unit() * (d.coin(0.7) ? 1.0f : d.uniform(0.3f, 2.0f));
      x.color = d.color();
      samples.push_back(x);
    }
    constexpr std::size_t kFloats = 4 + 3 + 8 * 3;
    const std::vector<float> gpu =
        evaluateProbe(generateSharesProbe(key, GlslDialect::Gl330Core), kSharesProbeVaryings, 10,
                      kFloats, key, s, samples);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (nearADiscontinuity(s, samples[i])) continue;
      const PointShares r = shadeShares(s, samples[i].p, samples[i].n, samples[i].color,
                                        Face::Front, scene.shadows.scalesAmbient, variant);
      std::vector<float> want(kFloats, 0.0f);
      glm::vec3 base(r.base), baseSecondary(0.0f);
      int e = 0, m = 0;
      for (std::size_t l = 0; l < s.lights.size(); ++l) {
        if (!s.lights[l].enabled()) continue;
        const glm::vec3 secondary =
            l < r.lightSecondary.size() ? r.lightSecondary[l] : glm::vec3(0);
        if ((key.shadowLights >> e) & 1u) {
          if (m < 4) {
            for (int c = 0; c < 3; ++c) {
              want[7 + std::size_t(6 * m + c)] = r.light[l][c];
              want[10 + std::size_t(6 * m + c)] = key.separateSpecular ? secondary[c] : 0.0f;
            }
          }
          ++m;
        } else {
          base += r.light[l];
          baseSecondary += secondary;
        }
        ++e;
      }
      for (int c = 0; c < 3; ++c) want[std::size_t(c)] = base[c];
      want[3] = r.base.a;
      for (int c = 0; c < 3; ++c)
        want[4 + std::size_t(c)] = key.separateSpecular ? baseSecondary[c] : 0.0f;
      float err = 0.0f;
      for (std::size_t j = 0; j < kFloats; ++j) {
        // Shares are unclamped: the tolerance is relative above 1.
        const float w = want[j], g = gpu[i * kFloats + j];
        err = std::max(err, std::abs(g - w) / std::max(1.0f, std::abs(w)));
      }
      ++compared;
      worst = std::max(worst, err);
      if (!(err <= 1e-4f) && ++over <= 5) {
        ADD_FAILURE() << "LIGHTLAB_SEED=" << seed << " state " << k << " (" << describe(key)
                      << ") sample " << i << ": error " << err;
      }
    }
  }
  std::printf("GLSL shares vs shadeShares(): %ld points, max relative error %.3g\n", compared,
              double(worst));
  EXPECT_EQ(over, 0);
  EXPECT_GT(compared, 1000);
}

}  // namespace
}  // namespace lightlab::gpu
