// GL_SHADOWS_LIGHTLAB: shadow maps for GL programs. A shadow map needs every caster before the
// lit pass, so while the switch is on glEnd hands its primitives to a recording (a PrimitiveSink)
// instead of the pipeline; drawShadowed, at the frame's end, fits each shadowing light's maps to
// the recorded lit triangles (raster/shadow_map.h), draws their depth passes through the
// pipeline's depth-only path, then draws everything recorded, in order, the lit triangles with
// the maps (PipelineState::shadows) — the CPU renderer's lookups, bias and filter.
//
// The space of the maps is eye space. A GL program has no camera apart from its modelview: the
// lights are stored in eye space when glLight is called, every vertex is lit in eye space, so
// eye space is the one space every recorded triangle and light agrees on (the "world" the
// fitting functions take, with the camera's view the identity). Bias and sizes are in eye units.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lightlab/gl/context.h"
#include "lightlab/gl/glext_lightlab.h"
#include "lightlab/raster/shadow_map.h"
#include "lightlab/raster/transform.h"

namespace lightlab::gl {

namespace {

// A frame's lookups with the maps they point into: the draws' states keep both alive until the
// pipeline has drawn them.
struct OwnedShadowFrame : raster::ShadowFrame {
  std::shared_ptr<const std::vector<raster::LightShadowMap>> maps;
};

bool finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The eye depths (−z) of the near and far planes of a GL projection matrix (column-major
// P[col][row]): glFrustum/gluPerspective (P[2][3] = −1, P[3][3] = 0) or glOrtho (P[2][3] = 0,
// P[3][3] = 1). False for any other matrix.
bool projectionPlanes(const glm::mat4& p, float& near, float& far) {
  if (p[2][3] == -1.0f && p[3][3] == 0.0f) {  // clip z = P22·z + P32, w = −z
    near = p[3][2] / (p[2][2] - 1.0f);
    far = p[3][2] / (p[2][2] + 1.0f);
  } else if (p[2][3] == 0.0f && p[3][3] == 1.0f && p[2][2] != 0.0f) {  // clip z = P22·z + P32
    near = (p[3][2] + 1.0f) / p[2][2];
    far = (p[3][2] - 1.0f) / p[2][2];
  } else {
    return false;
  }
  return std::isfinite(near) && std::isfinite(far) && far > near;
}

}  // namespace

struct Context::ShadowRecording final : PrimitiveSink {
  enum class Kind { Triangles, Lines, Points };
  /// One glEnd's primitives, as glEnd would have drawn them.
  struct Draw {
    raster::PipelineState state;
    Kind kind = Kind::Triangles;
    /// Lit (GL_LIGHTING on): its triangles cast shadows and receive them, lit by `lighting`.
    bool lit = false;
    std::shared_ptr<const LightingState> lighting;
    LightingVariant variant = LightingVariant::OpenGL;
    glm::mat4 projection{1.0f};
    std::array<LightShadowParams, kMaxLights> lights{};
    int pcfSize = 3;
    std::vector<raster::PipelineVertex> vertices;  ///< 3 per triangle, 2 per line, 1 per point
    std::vector<std::uint8_t> provoking;           ///< per triangle
  };
  std::vector<Draw> draws;
  std::size_t primitives = 0;

  void setState(const raster::PipelineState& s) override { draws.back().state = s; }
  void triangle(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1,
                const raster::PipelineVertex& v2, int provoking) override {
    Draw& d = draws.back();
    d.kind = Kind::Triangles;
    d.vertices.insert(d.vertices.end(), {v0, v1, v2});
    d.provoking.push_back(static_cast<std::uint8_t>(provoking));
    ++primitives;
  }
  void line(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1) override {
    Draw& d = draws.back();
    d.kind = Kind::Lines;
    d.vertices.insert(d.vertices.end(), {v0, v1});
    ++primitives;
  }
  void point(const raster::PipelineVertex& v) override {
    Draw& d = draws.back();
    d.kind = Kind::Points;
    d.vertices.push_back(v);
    ++primitives;
  }

  // The depth passes: one framebuffer and pipeline per map size, kept from frame to frame, on the
  // worker threads of the context's pipeline.
  struct Target {
    std::unique_ptr<raster::Framebuffer> fb;
    std::unique_ptr<raster::Pipeline> pipeline;
  };
  std::map<int, Target> targets;
  const raster::Pipeline* workersOf = nullptr;
  std::vector<glm::vec3> casters;  // the lit triangles' eye positions, 3 per triangle
  std::vector<std::uint32_t> indices;
  /// The last frame's maps, whose depth buffers the next frame's passes reuse (a fresh 2048²
  /// buffer costs the kernel's page zeroing: a third of a shadowed frame), and those buffers.
  std::shared_ptr<std::vector<raster::LightShadowMap>> lastMaps;
  std::vector<raster::Framebuffer::DepthBuffer> spare;
  raster::detail::TransformParams params{};
  raster::Pipeline::DeferredLighting noLighting{
      [](void*, std::span<raster::PipelineVertex>, std::span<const std::uint32_t>) {}, nullptr};

  Target& target(int size, int threads) {
    Target& t = targets[size];
    if (!t.pipeline) {
      t.fb = std::make_unique<raster::Framebuffer>(size, size);
      raster::PipelineOptions options;
      options.workersOf = workersOf;
      options.threads = threads;
      t.pipeline = std::make_unique<raster::Pipeline>(*t.fb, options);
    }
    return t;
  }

  static void fillClip(void* context, std::size_t, std::size_t begin, std::size_t end, float* x,
                       float* y, float* z, float* w) {
    const ShadowRecording& self = *static_cast<const ShadowRecording*>(context);
    const raster::detail::TransformPlanes clipOnly{nullptr, nullptr, nullptr, nullptr, nullptr,
                                                   nullptr, x,       y,       z,       w};
    raster::detail::transformVertices(self.params, &self.casters[begin].x, nullptr, end - begin,
                                      clipOnly);
  }

  // The depth pass of one view over every caster, depth only (as render/shadows.cpp draws it).
  void drawDepth(raster::ShadowView& v, int threads) {
    Target& t = target(v.size, threads);
    raster::Pipeline& p = *t.pipeline;
    p.clearDepth(1.0f, false);
    raster::PipelineState s;
    s.viewport = {0, 0, v.size, v.size};
    s.depthTest = true;
    s.depthFunc = DepthFunc::Less;
    s.colorMask = glm::bvec4(false);
    s.shadeMode = raster::ShadeMode::Flat;
    s.colorSum = false;
    s.cull = CullMode::None;
    const glm::mat4 identity(1.0f);
    const glm::mat3 identity3(1.0f);
    std::copy_n(&identity[0][0], 16, params.modelview);  // the casters are in eye space already
    std::copy_n(&v.clipFromWorld[0][0], 16, params.projection);
    std::copy_n(&identity3[0][0], 9, params.normal);
    params.rescale = 1.0f;
    params.normalize = false;
    raster::Pipeline::BatchDraw d;
    d.state = s;
    d.vertexCount = casters.size();
    d.indices = indices;
    d.provoking = 2;
    d.lighting = &noLighting;
    d.fillClip = &ShadowRecording::fillClip;
    p.drawBatch(
        std::span<const raster::Pipeline::BatchDraw>(&d, 1),
        [](void*, std::size_t, std::size_t, std::size_t, std::span<raster::PipelineVertex>) {},
        this);
    p.flush();
    const std::size_t n = std::size_t(v.size) * std::size_t(v.size);
    if (v.depth.size() != n) {
      // (Its contents do not matter: it becomes the next pass's buffer, which that clears.)
      const auto reuse =
          std::find_if(spare.begin(), spare.end(), [&](const auto& b) { return b.size() == n; });
      if (reuse != spare.end()) {
        v.depth = std::move(*reuse);
        spare.erase(reuse);
      } else {
        v.depth.assign(n, 1.0f);
      }
    }
    std::swap(v.depth, t.fb->depth);
  }
};

void Context::ShadowRecordingDeleter::operator()(ShadowRecording* r) const {
  delete r;
}

void Context::releaseShadowTargets() {
  if (shadowRecording_) {
    shadowRecording_->targets.clear();
    shadowRecording_->workersOf = nullptr;
  }
}

std::shared_ptr<const LightingState> Context::lightingSnapshot() {
  // A new snapshot only after a change: draws between changes share one (and the pipeline sees
  // one state for them).
  if (!lighting_.snapshot || lighting_.snapshotChanges != lighting_.state.changes()) {
    lighting_.snapshot = std::make_shared<const LightingState>(lighting_.state.get());
    lighting_.snapshotChanges = lighting_.state.changes();
  }
  return lighting_.snapshot;
}

PrimitiveSink& Context::shadowRecorder(bool lit) {
  if (!shadowRecording_) shadowRecording_.reset(new ShadowRecording());
  ShadowRecording::Draw& d = shadowRecording_->draws.emplace_back();
  d.lit = lit;
  if (lit) d.lighting = lightingSnapshot();
  d.variant = lighting_.variant;
  d.projection = projection();
  d.lights = shadows_.lights;
  d.pcfSize = shadows_.pcfSize;
  return *shadowRecording_;
}

std::size_t Context::shadowRecordedPrimitives() const {
  return shadowRecording_ ? shadowRecording_->primitives : 0;
}

void Context::drawShadowed() {
  if (!shadowRecording_ || shadowRecording_->draws.empty()) return;
  ShadowRecording& r = *shadowRecording_;
  using Draw = ShadowRecording::Draw;
  using Kind = ShadowRecording::Kind;
  std::vector<Draw> draws = std::move(r.draws);
  r.draws.clear();
  r.primitives = 0;
  if (!testSink_ && !pipelineSink_) return;
  if (r.workersOf != pipeline_.get()) {
    r.targets.clear();
    r.workersOf = pipeline_.get();
  }
  auto receives = [](const Draw& d) {
    return d.lit && d.kind == Kind::Triangles && d.lighting != nullptr;
  };

  // Each viewport is a scene of its own (a program that draws two views side by side sets the
  // camera, the lights and draws for each): the lit triangles drawn under one glViewport shadow
  // each other.
  std::vector<raster::PixelRect> viewports;
  for (const Draw& d : draws) {
    if (receives(d) &&
        std::find(viewports.begin(), viewports.end(), d.state.viewport) == viewports.end())
      viewports.push_back(d.state.viewport);
  }
  // The last frame's maps are read by nothing once the pipeline has drawn their frame: their
  // depth buffers go to the spares.
  // (A test's sink may keep the states: their maps are left alone.)
  if (r.lastMaps && pipeline_ && !testSink_) {
    pipeline_->flush();
    for (raster::LightShadowMap& m : *r.lastMaps) {
      for (raster::ShadowView& v : m.views) {
        if (!v.depth.empty()) r.spare.push_back(std::move(v.depth));
      }
    }
  }
  r.lastMaps.reset();
  std::vector<raster::LightShadowMap> maps;
  using MapChoice = std::array<int, kMaxLights>;  // per light: index into maps, or −1
  std::vector<MapChoice> choices(draws.size());
  for (MapChoice& c : choices) c.fill(-1);
  for (const raster::PixelRect& viewport : viewports) {
    auto inGroup = [&](const Draw& d) { return receives(d) && d.state.viewport == viewport; };
    // The casters (and receivers): the group's lit triangles, their eye-space corners.
    r.casters.clear();
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    const glm::mat4* viewProjection = nullptr;
    bool oneProjection = true;
    for (const Draw& d : draws) {
      if (!inGroup(d)) continue;
      for (const raster::PipelineVertex& v : d.vertices) {
        r.casters.push_back(v.pEye);
        if (finite(v.pEye)) lo = glm::min(lo, v.pEye), hi = glm::max(hi, v.pEye);
      }
      if (viewProjection == nullptr) {
        viewProjection = &d.projection;
      } else if (*viewProjection != d.projection) {
        oneProjection = false;
      }
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
    const raster::ShadowBox box{lo, hi};

    // The view a directional light's map is fitted to (the part of the casters it sees, in
    // cascades where it is deep): the group's projection when its draws share one that
    // glFrustum, gluPerspective or glOrtho made, between the casters' eye depths (as
    // render/shadows.cpp fits to the camera's). Otherwise the map covers all of the casters.
    std::array<glm::vec3, 8> corners{};
    float viewNear = 0.0f, viewFar = 0.0f;
    bool fitView = false;
    float cameraNear = 0.0f, cameraFar = 0.0f;
    if (viewProjection != nullptr && oneProjection &&
        projectionPlanes(*viewProjection, cameraNear, cameraFar)) {
      viewNear = std::numeric_limits<float>::max();
      for (int k = 0; k < 8; ++k) {
        const float d = -((k & 4) ? box.max.z : box.min.z);
        viewNear = std::min(viewNear, d), viewFar = std::max(viewFar, d);
      }
      viewNear = std::max(viewNear, cameraNear);
      viewFar = std::min(viewFar, cameraFar);
      fitView = viewFar > viewNear;
      if (fitView) {
        corners = raster::frustumCorners(glm::mat4(1.0f), *viewProjection, viewNear, viewFar);
      }
    }

    // The maps: one per light and distinct (light, parameters) among the group's draws (a
    // program that moves a light between draws gets a map for each place).
    struct MapKey {
      std::size_t light;
      glm::vec4 position;
      glm::vec3 direction;
      float cutoff;
      LightShadowParams params;
      int pcfSize;
      bool operator==(const MapKey&) const = default;
    };
    std::vector<MapKey> keys;
    const std::size_t first = maps.size();
    for (std::size_t k = 0; k < draws.size(); ++k) {
      const Draw& d = draws[k];
      if (!inGroup(d)) continue;
      for (std::size_t i = 0; i < kMaxLights && i < d.lighting->lights.size(); ++i) {
        const Light& l = d.lighting->lights[i];
        if (!l.enabled() || !d.lights[i].on) continue;
        const MapKey key{i,           l.position(), l.spotDirection(), l.spotCutoff(),
                         d.lights[i], d.pcfSize};
        const auto found = std::find(keys.begin(), keys.end(), key);
        if (found != keys.end()) {
          choices[k][i] = static_cast<int>(first + std::size_t(found - keys.begin()));
          continue;
        }
        raster::ShadowFilterParams filter;
        filter.bias = key.params.bias;
        filter.pcfSize = key.pcfSize;
        const int size = key.params.mapSize;
        if (l.isDirectional()) {
          maps.push_back(raster::directionalShadowMap(
              glm::vec3(key.position), box,
              fitView ? std::span<const glm::vec3>(corners) : std::span<const glm::vec3>(),
              viewNear, viewFar, 0, size, filter));
        } else {
          const glm::vec3 p = glm::vec3(key.position) / key.position.w;
          if (l.isSpot() && l.spotCutoff() <= raster::kMaxSpotMapCutoff) {
            maps.push_back(raster::spotShadowMap(p, key.direction, key.cutoff, box, size, filter));
          } else {
            maps.push_back(raster::pointShadowMap(p, box, size, filter));
          }
        }
        keys.push_back(key);
        choices[k][i] = static_cast<int>(maps.size() - 1);
      }
    }
    // The group's depth passes.
    r.indices.resize(r.casters.size());
    for (std::size_t i = 0; i < r.indices.size(); ++i) r.indices[i] = static_cast<std::uint32_t>(i);
    for (std::size_t m = first; m < maps.size(); ++m) {
      for (raster::ShadowView& v : maps[m].views) r.drawDepth(v, threads_);
    }
  }
  r.spare.clear();
  const auto owned = std::make_shared<std::vector<raster::LightShadowMap>>(std::move(maps));
  if (!owned->empty()) r.lastMaps = owned;

  // Everything recorded, in order; the lit triangles of a draw with a shadowing light through
  // the per-pixel path, Gouraud and flat shading by shares (the CPU renderer's way).
  std::map<MapChoice, std::shared_ptr<const raster::ShadowFrame>> frames;
  PrimitiveSink& out = sink();
  for (std::size_t k = 0; k < draws.size(); ++k) {
    const Draw& d = draws[k];
    raster::PipelineState state = d.state;
    const MapChoice& choice = choices[k];
    if (std::any_of(choice.begin(), choice.end(), [](int m) { return m >= 0; })) {
      std::shared_ptr<const raster::ShadowFrame>& frame = frames[choice];
      if (!frame) {
        auto f = std::make_shared<OwnedShadowFrame>();
        f->maps = owned;
        for (std::size_t i = 0; i < kMaxLights; ++i) {
          f->bind(i, choice[i] >= 0 ? &(*owned)[static_cast<std::size_t>(choice[i])] : nullptr,
                  glm::mat4(1.0f));
        }
        frame = std::move(f);
      }
      state.shadows = frame;
      if (state.shadeMode != raster::ShadeMode::PerPixel) {
        state.shares = state.shadeMode == raster::ShadeMode::Flat
                           ? raster::PipelineState::Shares::Flat
                           : raster::PipelineState::Shares::Smooth;
        state.shadeMode = raster::ShadeMode::PerPixel;
      }
      state.lighting = d.lighting;
      state.variant = d.variant;
    }
    out.setState(state);
    const std::vector<raster::PipelineVertex>& v = d.vertices;
    switch (d.kind) {
      case Kind::Triangles:
        for (std::size_t t = 0; t < d.provoking.size(); ++t)
          out.triangle(v[3 * t], v[3 * t + 1], v[3 * t + 2], d.provoking[t]);
        break;
      case Kind::Lines:
        for (std::size_t i = 0; i + 1 < v.size(); i += 2) out.line(v[i], v[i + 1]);
        break;
      case Kind::Points:
        for (const raster::PipelineVertex& p : v) out.point(p);
        break;
    }
  }
}

}  // namespace lightlab::gl
