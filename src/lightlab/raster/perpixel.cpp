// Per-pixel (Phong) lighting of a triangle's fragments: see TriangleRasterizer (triangles.h).
// With shadow maps (PipelineState::shadows) each light's visibility from each fragment is looked
// up and multiplies its terms; under `shares` (Gouraud, flat and interpolated shading with
// shadows) the fragments take their colours from the triangle's vertices lit per light instead.
#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/lighting/shade.h"
#include "lightlab/raster/shadow_map.h"
#include "lightlab/raster/triangles.h"

namespace lightlab::raster {
namespace {

constexpr std::size_t kCapacity = detail::FragmentSink::kCapacity;
static_assert(kCapacity % 16 == 0, "the shadow lookup reads the sink's planes in whole vectors");
constexpr std::size_t kMaxLanes = 16;  // floats in the widest SIMD target's vector (AVX-512)

// Scratch of one thread's shadowed fragments: per light a visibility plane, and a triangle's
// shares.
struct ShadowScratch {
  std::vector<float> visibility;     // lights × kCapacity
  std::vector<const float*> planes;  // per light (null: no map)
  std::vector<float> shares;         // 3 vertices × planes
  std::vector<float*> lightPlanes;   // 3 per light
  std::vector<float*> secondaryPlanes;
  std::vector<std::size_t> lit;           // the enabled lights
  std::vector<ShadowReceiver> receivers;  // per light: the triangle's prepared lookup
};

ShadowScratch& scratch() {
  thread_local ShadowScratch s;
  return s;
}

// The state's lighting, or OpenGL's defaults without one.
const LightingState& lightingOf(const PipelineState& s) {
  static const LightingState kDefaultLighting;
  return s.lighting ? *s.lighting : kDefaultLighting;
}

// The unit normal of the triangle's plane in eye space (zero when degenerate).
glm::vec3 planeNormal(const Vertex* const* v) {
  const glm::vec3 n = glm::cross(v[1]->pEye - v[0]->pEye, v[2]->pEye - v[0]->pEye);
  const float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f);
}

}  // namespace

void TriangleRasterizer::shadeFragments(detail::FragmentSink& sink, const PipelineState& s,
                                        const LightingState& lighting, const ShadePlan* plan,
                                        bool back, bool late, const TexCoordField* field,
                                        const float* const* visibility, bool scalesAmbient) {
  float out[8][kCapacity];  // primary RGBA, secondary RGBA
  const std::size_t n = sink.count;
  sink.count = 0;
  VertexBatch vb{n,          sink.in[0], sink.in[1], sink.in[2], sink.in[3], sink.in[4],
                 sink.in[5], sink.in[6], sink.in[7], sink.in[8], sink.in[9]};
  if (visibility != nullptr) {
    vb.visibility = visibility;
    vb.visibilityScalesAmbient = scalesAmbient;
  }
  ShadedBatch shaded;
  (back ? shaded.back : shaded.front) = {out[0], out[1], out[2], out[3]};
  (back ? shaded.backSecondary : shaded.frontSecondary) = {out[4], out[5], out[6], out[7]};
  if (plan != nullptr) {
    shadeBatch(lighting, *plan, vb, shaded, s.variant);
  } else {
    shadeBatch(lighting, vb, shaded, s.variant);
  }
  if (s.fog) {
    // The fragments' fog factors in SIMD lanes, from their eye-space z (fog.h).
    alignas(64) float fog[kCapacity + detail::FragmentSink::kPadding];
    fogFactors(FogConstants(*s.fog), sink.in[2], n, fog);
    for (std::size_t i = 0; i < n; ++i) {
      writeColor(s, sink.pixel[i], late ? sink.z[i] : 0.0f,
                 {out[0][i], out[1][i], out[2][i], out[3][i]}, {out[4][i], out[5][i], out[6][i]},
                 {sink.st[0][i], sink.st[1][i]}, fog[i], field);
    }
    return;
  }
  if (plainWrite(s)) {
    // writePlain in SIMD lanes (unless the pipeline runs without) where the texture allows
    // (none, or textureLanes'): the batch's texels and texture function, the colour sum and
    // the bytes, the same bits as writePlain fragment by fragment.
    if (simd && (!s.texture || texturesInLanes(*s.texture, s.texEnv))) {
      float* const primary[4] = {out[0], out[1], out[2], out[3]};
      if (s.texture) textureLanes(*s.texture, s.texEnv, sink.st[0], sink.st[1], primary, n);
      const float* const rgba[4] = {out[0], out[1], out[2], out[3]};
      const float* const secondary[3] = {out[4], out[5], out[6]};
      detail::writePlainSpan(rgba, secondary, s.colorSum, sink.pixel, n,
                             reinterpret_cast<std::uint32_t*>(fb.color.data()));
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      writePlain(s, sink.pixel[i], {out[0][i], out[1][i], out[2][i], out[3][i]},
                 {out[4][i], out[5][i], out[6][i]}, {sink.st[0][i], sink.st[1][i]}, field);
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    writeColor(s, sink.pixel[i], late ? sink.z[i] : 0.0f,
               {out[0][i], out[1][i], out[2][i], out[3][i]}, {out[4][i], out[5][i], out[6][i]},
               {sink.st[0][i], sink.st[1][i]}, 1.0f, field);
  }
}

void TriangleRasterizer::flushCarry(PerPixelCarry& c) {
  if (c.sink.count == 0) return;
  const PipelineState& s = *c.state;
  shadeFragments(c.sink, s, lightingOf(s), c.plan, c.back, false, nullptr, nullptr, false);
}

std::size_t TriangleRasterizer::rasterizePerPixel(const Triangle& t, const PipelineState& s, int x0,
                                                  int y0, int x1, int y1, const TileOwners* owners,
                                                  std::uint32_t ownerId, PerPixelCarry* carry) {
  const LightingState& lighting = lightingOf(s);
  const ShadePlan* const plan =
      shadePlans != nullptr && s.lighting && s.shadeMode == ShadeMode::PerPixel
          ? &shadePlans[t.state()]
          : nullptr;
  detail::FragmentSink local;
  const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
  // A mipmapped texture's level of detail reads the coordinates at each fragment's quad.
  TexCoordField stField;  // set below when the level of detail needs it (read only then)
  const TexCoordField* field = nullptr;
  if (s.texture && s.texture->needsLod()) {
    glm::vec3 plane[3];
    planesOf(t, plane);
    const float invW[3] = {rasterVertices[t.v[0]].invW, rasterVertices[t.v[1]].invW,
                           rasterVertices[t.v[2]].invW};
    stField = texCoordFieldOf(plane, invW, v);
    field = &stField;
  }
  // Shadows: each light's visibility plane over the sink's fragments.
  const ShadowFrame* shadows = s.shadows.get();
  const std::size_t lightCount = lighting.lights.size();
  ShadowScratch* sc = nullptr;
  glm::vec3 nPlane(0.0f);
  const bool shares = shadows != nullptr && s.shares != PipelineState::Shares::Off;
  const bool separate = lighting.model.colorControl == ColorControl::SeparateSpecularColor;
  // Under the alpha or stencil test the fragment stage tests the depth (sink.z) after the colour:
  // the one-pixel path alone records it.
  const bool late = s.ops.beforeDepth() && owners == nullptr;
  // A run's fragments go on in its sink, after the earlier triangles' (shaded and written in
  // their order), unless this one needs what only it has: shadow lookups, the late depth test,
  // a level of detail, visible-only shading.
  const bool carried =
      carry != nullptr && shadows == nullptr && !late && field == nullptr && owners == nullptr;
  detail::FragmentSink& sink = carried ? carry->sink : local;
  if (carried) {
    // (The span kernel adds a vector of fragments before it checks for room: up to 16 lanes.)
    if (carry->state != &s || carry->back != t.backFacing() ||
        carry->sink.count + kMaxLanes > kCapacity) {
      flushCarry(*carry);
    }
    carry->state = &s;
    carry->plan = plan;
    carry->back = t.backFacing();
  } else if (carry != nullptr) {
    flushCarry(*carry);
  }
  if (shadows != nullptr) {
    sc = &scratch();
    sc->visibility.resize(lightCount * kCapacity);
    sc->planes.assign(lightCount, nullptr);
    for (std::size_t i = 0; i < lightCount && i < shadows->lights.size(); ++i) {
      if (shadows->lights[i].map != nullptr) sc->planes[i] = &sc->visibility[i * kCapacity];
    }
    nPlane = planeNormal(v);
    sc->receivers.resize(lightCount);
  }
  // Each light's lookup prepared once for the triangle's fragments (its views' constants, the
  // plane's slope in each), whatever batches they come in: at the first batch (a triangle is
  // rasterized once per tile it touches, and many of those pieces have no fragment).
  bool receiversPrepared = false;
  auto prepareReceivers = [&] {
    receiversPrepared = true;
    for (std::size_t i = 0; i < lightCount; ++i) {
      if (sc->planes[i] == nullptr) continue;
      ShadowFragments f;
      // Which fragments the light reaches (under shares their colours are the vertices': every
      // fragment's visibility counts).
      if (!shares) {
        f.nx = f.ny = f.nz = sc->visibility.data();  // (present: the normals come with each batch)
        f.light = &lighting.lights[i];
      }
      f.back = t.backFacing();
      f.planePoint = &v[0]->pEye;
      f.ambientScales = shadows->scalesAmbient;
      f.padded = true;  // the sink's planes hold kCapacity floats, whole vectors
      prepareShadowReceiver(shadows->lights[i], f, nPlane, sc->receivers[i]);
    }
  };
  // The shares likewise, at the first batch (a piece without fragments needs none).
  bool sharesPrepared = false;
  auto prepareShares = [&] {
    sharesPrepared = true;
    // The shares of the vertices whose colours the fragments take (shadeShares, unclamped):
    // plane q of vertex k at shares[q·3 + k].
    // Per vertex: base RGBA, then RGB per light (and secondary).
    const std::size_t sharePlanes = 4 + 3 * lightCount * (separate ? 2 : 1);
    sc->shares.assign(sharePlanes * 3, 0.0f);
    sc->lightPlanes.resize(3 * lightCount);
    sc->secondaryPlanes.resize(separate ? 3 * lightCount : 0);
    float* base = sc->shares.data();
    for (std::size_t q = 0; q < 3 * lightCount; ++q) {
      sc->lightPlanes[q] = base + (4 + q) * 3;
      if (separate) sc->secondaryPlanes[q] = base + (4 + 3 * lightCount + q) * 3;
    }
    const bool flat = s.shares == PipelineState::Shares::Flat;
    const Vertex* from[3] = {v[0], v[1], v[2]};
    if (flat) from[0] = &vertexPool[t.provoking()];
    const std::size_t n = flat ? 1 : 3;
    float in[10][3];
    for (std::size_t k = 0; k < n; ++k) {
      const Vertex& u = *from[k];
      const float a[10] = {u.pEye.x, u.pEye.y,  u.pEye.z,  u.nEye.x,  u.nEye.y,
                           u.nEye.z, u.color.r, u.color.g, u.color.b, u.color.a};
      for (int c = 0; c < 10; ++c) in[c][k] = a[c];
    }
    // Normals as the vertex stage gives them (the per-vertex models light the vertex's normal
    // as given).
    const VertexBatch vb{n, in[0], in[1], in[2], in[3], in[4], in[5], in[6], in[7], in[8], in[9]};
    const ShareOutput so{
        {base, base + 3, base + 6, base + 9}, sc->lightPlanes, sc->secondaryPlanes};
    shadeShares(lighting, vb, t.backFacing() ? Face::Back : Face::Front, shadows->scalesAmbient, so,
                s.variant);
    if (flat) {  // the provoking vertex's shares at all three corners
      for (std::size_t q = 0; q < sharePlanes; ++q) base[q * 3 + 1] = base[q * 3 + 2] = base[q * 3];
    }
    sc->lit.clear();
    for (std::size_t i = 0; i < lightCount; ++i) {
      if (lighting.lights[i].enabled()) sc->lit.push_back(i);
    }
  };
  auto shadeSink = [&] {
    const std::size_t n = sink.count;
    if (shadows != nullptr) {
      if (!receiversPrepared) prepareReceivers();
      if (shares && !sharesPrepared) prepareShares();
      for (std::size_t i = 0; i < lightCount; ++i) {
        if (sc->planes[i] == nullptr) continue;
        const bool normals = !shares;
        shadowVisibilities(sc->receivers[i], n, sink.in[0], sink.in[1], sink.in[2],
                           normals ? sink.in[3] : nullptr, normals ? sink.in[4] : nullptr,
                           normals ? sink.in[5] : nullptr, &sc->visibility[i * kCapacity]);
      }
    }
    if (shares) {
      // The fragment's weights came through as its "colour" (vertex k's: the k-th unit vector):
      // g = b1, b = b2. Each share interpolates as Fragments::interp does.
      const float* b1 = sink.in[7];
      const float* b2 = sink.in[8];
      const float* sh = sc->shares.data();
      auto at = [&](std::size_t q, std::size_t i) {
        const float a0 = sh[q * 3];
        return a0 + (sh[q * 3 + 1] - a0) * b1[i] + (sh[q * 3 + 2] - a0) * b2[i];
      };
      for (std::size_t i = 0; i < n; ++i) {
        glm::vec4 primary(at(0, i), at(1, i), at(2, i), at(3, i));
        glm::vec3 secondary(0.0f);
        for (std::size_t l : sc->lit) {
          const float vis = sc->planes[l] != nullptr ? sc->planes[l][i] : 1.0f;
          const std::size_t q = 4 + 3 * l;
          primary.r += vis * at(q, i);
          primary.g += vis * at(q + 1, i);
          primary.b += vis * at(q + 2, i);
          if (separate) {
            const std::size_t r = 4 + 3 * lightCount + 3 * l;
            secondary += vis * glm::vec3(at(r, i), at(r + 1, i), at(r + 2, i));
          }
        }
        primary = glm::clamp(primary, 0.0f, 1.0f);
        secondary = glm::clamp(secondary, 0.0f, 1.0f);
        writeColor(s, sink.pixel[i], late ? sink.z[i] : 0.0f, primary, secondary,
                   {sink.st[0][i], sink.st[1][i]},
                   s.fog ? fogFactor(*s.fog, std::fabs(sink.in[2][i])) : 1.0f, field);
      }
      sink.count = 0;
      return;
    }
    shadeFragments(sink, s, lighting, plan, t.backFacing(), late, field,
                   shadows != nullptr ? sc->planes.data() : nullptr,
                   shadows != nullptr && shadows->scalesAmbient);
  };
  sink.full = [](void* context) { (*static_cast<decltype(shadeSink)*>(context))(); };
  sink.context = &shadeSink;
  // Under shares the colour attribute carries the perspective-correct weights instead.
  auto colorOf = [&](int k) {
    return shares ? glm::vec4(k == 0, k == 1, k == 2, 1.0f) : v[k]->color;
  };
  std::size_t count = 0;
  if (simd && !late && std::min(x1, t.fixed.maxX) - std::max(x0, t.fixed.minX) >= kSpanMinWidth) {
    detail::PerPixelJob j;
    spanCoverage(t, s, x0, y0, x1, y1, true, j.span);
    if (owners != nullptr) {
      j.span.owner = owners->id;
      j.span.ownerX0 = owners->x0;
      j.span.ownerY0 = owners->y0;
      j.span.ownerStride = kTileSize;
      j.span.ownerId = ownerId;
    }
    for (int k = 0; k < 3; ++k) {
      const Vertex& u = *v[k];
      const glm::vec4 c = colorOf(k);
      const float a[12] = {u.pEye.x, u.pEye.y, u.pEye.z, u.nEye.x, u.nEye.y, u.nEye.z,
                           c.r,      c.g,      c.b,      c.a,      u.st.x,   u.st.y};
      std::copy(a, a + 12, j.attributes[k]);
    }
    j.textured = s.texture != nullptr;
    count = detail::rasterizePerPixelSpan(j, sink);
  } else {
    const DepthPlane depth = depthPlaneOf(t);
    const float invW[3] = {rasterVertices[t.v[0]].invW, rasterVertices[t.v[1]].invW,
                           rasterVertices[t.v[2]].invW};
    glm::vec3 plane[3];
    planesOf(t, plane);
    const glm::vec4 colors[3] = {colorOf(0), colorOf(1), colorOf(2)};
    forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
      count += std::size_t(last - first + 1);
      for (int x = first; x <= last; ++x) {
        const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
        const float z = depthAt(depth, x, y);
        if (owners != nullptr ? owners->at(x, y) != ownerId : !depthTest(s, p, z)) continue;
        const Weights w = weightsAt(plane, invW, x, y);
        const glm::vec3 pEye = interp<3>(v, w.b, &Vertex::pEye);
        glm::vec3 n = interp<3>(v, w.b, &Vertex::nEye);
        const float len = glm::length(n);
        if (len > 0.0f) n /= len;
        const glm::vec4 color =
            colors[0] + (colors[1] - colors[0]) * w.b[1] + (colors[2] - colors[0]) * w.b[2];
        const std::size_t i = sink.count++;
        sink.pixel[i] = std::uint32_t(p);
        sink.z[i] = z;
        const float values[10] = {pEye.x, pEye.y,  pEye.z,  n.x,     n.y,
                                  n.z,    color.r, color.g, color.b, color.a};
        for (int k = 0; k < 10; ++k) sink.in[k][i] = values[k];
        if (s.texture) {
          const glm::vec2 st = interp<3>(v, w.b, &Vertex::st);
          sink.st[0][i] = st.x;
          sink.st[1][i] = st.y;
        }
        if (sink.count == kCapacity) shadeSink();
      }
    });
  }
  if (sink.count > 0 && !carried) shadeSink();
  return count;
}

}  // namespace lightlab::raster
