#include "lightlab/trace/frame.h"

#include <algorithm>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lightlab/geometry/normals.h"
#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::trace::detail {

Device::Device() {
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(device_, &Device::onError, this);
}

Device::~Device() {
  rtcReleaseDevice(device_);
}

void Device::onError(void* self, RTCError code, const char* message) {
  auto& d = *static_cast<Device*>(self);
  if (d.error_.empty()) {
    d.error_ = std::string(message != nullptr ? message : "error") + " (RTCError " +
               std::to_string(int(code)) + ")";
  }
}

void Device::check(const char* what) {
  if (error_.empty()) return;
  const std::string message = "Embree: " + std::string(what) + ": " + error_;
  error_.clear();
  throw std::runtime_error(message);
}

Frame::~Frame() {
  release();
}

void Frame::release() {
  if (rtc != nullptr) rtcReleaseScene(rtc);
  rtc = nullptr;
}

namespace {

// The lighting core's inputs of attributes [first, first + m) of an object, as the planes of a
// VertexBatch (m ≤ kBlock): each attribute's mesh vertex (itself, or the corner's) gives the
// position and colour, the attribute its normal.
constexpr std::size_t kBlock = 256;
struct InputBlock {
  enum Plane { Px, Py, Pz, Nx, Ny, Nz, R, G, B, A, kInputs };
  float in[kInputs][kBlock];

  VertexBatch gather(const ObjectData& o, std::size_t first, std::size_t m) {
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t a = first + i;
      const std::uint32_t v = o.perCorner ? o.vertex(a / 3, int(a % 3)) : std::uint32_t(a);
      const glm::vec3& p = o.pEye[v];
      const glm::vec3& nrm = o.nEye[a];
      const glm::vec4 c = o.color(v);
      const float values[kInputs] = {p.x, p.y, p.z, nrm.x, nrm.y, nrm.z, c.r, c.g, c.b, c.a};
      for (int k = 0; k < kInputs; ++k) in[k][i] = values[k];
    }
    return {m, in[Px], in[Py], in[Pz], in[Nx], in[Ny], in[Nz], in[R], in[G], in[B], in[A]};
  }
};

// The lit colours of an object's attributes, in batches through shadeBatch (as render/'s
// deferred vertex lighting does: the same inputs, so the same bits).
void lightVertices(ObjectData& o, LightingVariant variant) {
  const std::size_t n = o.nEye.size();
  const bool twoSide = o.lighting.model.twoSide;
  const bool separate = o.lighting.model.colorControl == ColorControl::SeparateSpecularColor;
  o.front.resize(n);
  o.back.resize(twoSide ? n : 0);
  o.frontSecondary.resize(separate ? n : 0);
  o.backSecondary.resize(twoSide && separate ? n : 0);
  InputBlock inputs;
  float out[16][kBlock];
  auto planes = [&](int side) {
    return ColorPlanes{out[4 * side], out[4 * side + 1], out[4 * side + 2], out[4 * side + 3]};
  };
  const ShadedBatch shaded{planes(0), twoSide ? planes(1) : ColorPlanes{},
                           separate ? planes(2) : ColorPlanes{},
                           twoSide && separate ? planes(3) : ColorPlanes{}};
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t m = std::min(kBlock, n - first);
    shadeBatch(o.lighting, inputs.gather(o, first, m), shaded, variant);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t a = first + i;
      auto color = [&](int side) {
        return glm::vec4(out[4 * side][i], out[4 * side + 1][i], out[4 * side + 2][i],
                         out[4 * side + 3][i]);
      };
      o.front[a] = color(0);
      if (twoSide) o.back[a] = color(1);
      if (separate) o.frontSecondary[a] = glm::vec3(color(2));
      if (twoSide && separate) o.backSecondary[a] = glm::vec3(color(3));
    }
  }
}

}  // namespace

Globals globalsOf(const Scene& s) {
  Globals g;
  g.maxDepth = s.trace.maxDepth;
  g.samples = s.trace.samples;
  g.adaptive = s.trace.adaptive;
  g.threshold = s.trace.threshold;
  g.adaptiveDepth = s.trace.adaptiveDepth;
  for (const Object& o : s.objects) {
    g.optics.push_back(
        {o.optics.reflectance, o.optics.transmittance, o.optics.ior, o.optics.fresnel});
    g.castsShadows.push_back(o.castsShadows);
  }
  // Radius and bias are world units; eye space is the camera's, whose scale (1 for gluLookAt)
  // is the length of the view matrix's first column.
  const float scale = glm::length(glm::vec3(s.camera.viewFromWorld[0]));
  g.scalesAmbient = s.shadows.scalesAmbient;
  for (std::size_t i = 0; i < s.lighting.lights.size(); ++i) {
    const LightShadow l = lightShadow(s.lightShadows, i);
    LightRays r;
    r.on = s.lighting.lights[i].enabled() && shadowMode(s.shadows, l) == ShadowMode::Ray;
    r.radius = l.radius * scale;
    r.samples = std::max(1, l.samples);
    r.bias = shadowBias(s.shadows, l) * scale;
    g.anyShadows = g.anyShadows || r.on;
    g.shadows.push_back(r);
  }
  return g;
}

// Shadowed per-vertex shading: each attribute's shares (shadeShares) for one side, plane-major
// (plane k of attribute a at k·n + a): base r, g, b, a, then r, g, b of each light, then the
// secondary r, g, b of each light.
static void shareVertices(ObjectData& o, Face side, std::vector<float>& planes,
                          LightingVariant variant) {
  const std::size_t n = o.nEye.size();
  const std::size_t lights = o.lighting.lights.size();
  planes.assign(ObjectData::sharePlanes(lights) * n, 0.0f);
  auto plane = [&](std::size_t k, std::size_t first) { return &planes[k * n + first]; };
  InputBlock inputs;
  std::vector<float*> light(3 * lights), secondary(3 * lights);
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t m = std::min(kBlock, n - first);
    for (std::size_t k = 0; k < 3 * lights; ++k) {
      light[k] = plane(4 + k, first);
      secondary[k] = plane(4 + 3 * lights + k, first);
    }
    const VertexBatch batch = inputs.gather(o, first, m);
    const ShareOutput out{
        {plane(0, first), plane(1, first), plane(2, first), plane(3, first)}, light, secondary};
    shadeShares(o.lighting, batch, side, o.scalesAmbient, out, variant);
  }
}

namespace {

std::uint64_t hashOf(const Mesh& mesh) {
  std::uint64_t h = 0xcbf29ce484222325;
  auto words = [&](const void* data, std::size_t count) {
    const auto* w = static_cast<const std::uint32_t*>(data);
    for (std::size_t i = 0; i < count; ++i) h = (h ^ w[i]) * 0x100000001b3;
  };
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
  words(mesh.positions.data(), 3 * mesh.positions.size());
  words(mesh.indices.data(), mesh.indices.size());
  return h ^ mesh.positions.size();
}

// The eye-space positions, normals (per corner for interpolated shading) and face normals.
void eyeGeometry(ObjectData& o, const Scene& s) {
  const Object& obj = *o.obj;
  const Mesh& mesh = *o.mesh;
  const glm::mat4 viewFromObject = s.camera.viewFromWorld * obj.worldFromObject;
  const NormalTransform nt =
      makeNormalTransform(viewFromObject, s.raster.normalize, s.raster.rescaleNormal);
  o.pEye.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    o.pEye[v] = glm::vec3(viewFromObject * glm::vec4(mesh.positions[v], 1.0f));
  }
  const std::size_t triangles = mesh.indices.size() / 3;
  if (o.perCorner) {
    o.nEye.resize(3 * triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
      const glm::vec3 n = transformNormal(nt, lightlab::faceNormal(mesh, t));
      for (int k = 0; k < 3; ++k) o.nEye[3 * t + std::size_t(k)] = n;
    }
  } else {
    o.nEye.resize(mesh.normals.size());
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
      o.nEye[v] = transformNormal(nt, mesh.normals[v]);
    }
  }
  o.faceNormal.resize(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3& a = o.pEye[o.vertex(t, 0)];
    o.faceNormal[t] = glm::cross(o.pEye[o.vertex(t, 1)] - a, o.pEye[o.vertex(t, 2)] - a);
  }
}

// Which lights give attribute a anything (ObjectData::sharesLit), from its share planes.
void litMasks(const std::vector<float>& planes, std::size_t n, std::size_t lights,
              std::vector<std::uint64_t>& masks) {
  masks.assign(n, 0);
  for (std::size_t l = 0; l < lights; ++l) {
    const std::uint64_t bit = l < 64 ? std::uint64_t(1) << l : ~std::uint64_t(0);
    for (const std::size_t k : {4 + 3 * l, 4 + 3 * lights + 3 * l}) {
      for (std::size_t c = 0; c < 3; ++c) {
        const float* plane = &planes[(k + c) * n];
        for (std::size_t a = 0; a < n; ++a) {
          if (plane[a] != 0.0f) masks[a] |= bit;  // NaN too
        }
      }
    }
  }
}

// The per-vertex colours (not Phong): lit, or split by light where shadows need it.
void vertexColours(ObjectData& o, const Globals& globals, LightingVariant variant) {
  o.scalesAmbient = globals.scalesAmbient;
  o.shares[0].clear(), o.shares[1].clear();
  o.sharesLit[0].clear(), o.sharesLit[1].clear();
  if (o.perVertexLighting && globals.anyShadows) {
    // Shadows: the colour per vertex split by light, combined per hit with its visibility.
    const std::size_t n = o.attributes(), lights = o.lighting.lights.size();
    shareVertices(o, Face::Front, o.shares[0], variant);
    litMasks(o.shares[0], n, lights, o.sharesLit[0]);
    if (o.lighting.model.twoSide) {
      shareVertices(o, Face::Back, o.shares[1], variant);
      litMasks(o.shares[1], n, lights, o.sharesLit[1]);
    }
    o.front.clear(), o.back.clear(), o.frontSecondary.clear(), o.backSecondary.clear();
  } else if (o.perVertexLighting) {
    lightVertices(o, variant);
  } else {
    o.front.clear(), o.back.clear(), o.frontSecondary.clear(), o.backSecondary.clear();
  }
}

// Object id's eye-space triangles as an Embree geometry attached to rtc.
void attachGeometry(Device& device, RTCScene rtc, const ObjectData& o, std::size_t id,
                    bool castsShadows) {
  const Mesh& mesh = *o.mesh;
  const std::size_t triangles = mesh.indices.size() / 3;
  RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), o.pEye.size()));
  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), triangles));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(g);
    device.check("rtcSetNewGeometryBuffer");
    throw std::runtime_error("Embree: rtcSetNewGeometryBuffer failed");
  }
  for (std::size_t v = 0; v < o.pEye.size(); ++v) {
    vertices[3 * v] = o.pEye[v].x, vertices[3 * v + 1] = o.pEye[v].y,
                 vertices[3 * v + 2] = o.pEye[v].z;
  }
  std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
  // Mask bit 0: seen by camera, reflection and refraction rays; bit 1: by shadow rays.
  rtcSetGeometryMask(g, castsShadows ? kSeenMask | kShadowMask : kSeenMask);
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(rtc, g, unsigned(id));
  rtcReleaseGeometry(g);
}

}  // namespace

bool Frame::keepsBvh(const Scene& s) {
  // The BVH depends on the eye-space triangles and the shadow masks alone: when those are the
  // previous frame's (the studio dragging a light, editing a material, refining), it is kept.
  std::vector<Key> keys(s.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Object& obj = s.objects[i];
    keys[i] = {obj.mesh, hashOf(*obj.mesh), s.camera.viewFromWorld * obj.worldFromObject,
               obj.castsShadows};
  }
  const bool same =
      rtc != nullptr && keys.size() == keys_.size() &&
      std::equal(keys.begin(), keys.end(), keys_.begin(), [](const Key& a, const Key& b) {
        return !a.mesh.owner_before(b.mesh) && !b.mesh.owner_before(a.mesh) && !a.mesh.expired() &&
               a.hash == b.hash && a.viewFromObject == b.viewFromObject &&
               a.castsShadows == b.castsShadows;
      });
  keys_ = std::move(keys);
  return same;
}

void Frame::build(Device& device, const Scene& s) {
  const bool same = keepsBvh(s);
  bvhReused = same;
  if (!same) release();
  scene = &s;
  camera.width = s.width;
  camera.height = s.height;
  camera.setProjection(s.camera.clipFromView(float(s.width) / float(s.height)));
  eyeLighting(s, eyeLights);
  globals = globalsOf(s);

  objects.resize(s.objects.size());
  if (!same) rtc = rtcNewScene(device.get());
  // Robust: watertight edges, so that a ray through a shared edge finds one of its triangles
  // (the rasterizer's top-left rule covers such a pixel exactly once). The context filter
  // (trace.cpp) culls faces and gathers every hit where the depth test needs it.
  rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(rtc, RTC_BUILD_QUALITY_MEDIUM);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Object& obj = s.objects[i];
    ObjectData& o = objects[i];
    o.obj = &obj;
    o.mesh = obj.mesh.get();
    o.lighting = eyeLights;
    o.lighting.front = obj.front;
    o.lighting.back = obj.back;
    o.lighting.colorMaterial = obj.colorMaterial;
    o.perCorner = s.shading == Shading::Interpolated;
    o.perVertexLighting = s.shading != Shading::Phong;
    eyeGeometry(o, s);
    o.faceUnit.clear();
    if (globals.optics[i].any()) {
      o.faceUnit.resize(o.faceNormal.size());
      for (std::size_t t = 0; t < o.faceNormal.size(); ++t) {
        o.faceUnit[t] = glm::normalize(o.faceNormal[t]);
      }
    }
    vertexColours(o, globals, s.variant);
    if (same || o.mesh->indices.size() / 3 == 0 || o.mesh->positions.empty()) continue;
    attachGeometry(device, rtc, o, i, globals.castsShadows[i]);
  }
  if (same) return;
  rtcCommitScene(rtc);
  device.check("building the scene");
}

}  // namespace lightlab::trace::detail
