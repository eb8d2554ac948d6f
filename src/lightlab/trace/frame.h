// What the ray tracer prepares once a frame (frame.cpp) and every tile reads (trace.cpp): each
// object in eye space — its vertices as Embree's triangles (one geometry per object, geomID =
// object index), the per-vertex inputs of the lighting core, the lit vertex colours of the
// per-vertex shading models and each triangle's facing normal — and the camera's rays.
// Private to trace/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/scene/camera_rays.h"
#include "lightlab/scene/scene.h"

namespace lightlab::trace::detail {

/// What the ray tracer adds to the local model, gathered from the scene (globalsOf): the trace
/// settings, each object's optics and each light's shadow rays.
struct ObjectOptics {
  glm::vec3 reflectance{0.0f};    ///< RGB [0, 1]: weight of the mirror-reflected colour
  glm::vec3 transmittance{0.0f};  ///< RGB [0, 1]: weight of the refracted colour
  float ior = 1.5f;               ///< the inside's index of refraction (the outside's is 1)
  bool fresnel = false;           ///< Schlick's F scales reflection, 1 − F refraction
  bool any() const { return reflectance != glm::vec3(0.0f) || transmittance != glm::vec3(0.0f); }
};
struct LightRays {
  bool on = false;      ///< this light's visibility comes from shadow rays
  float radius = 0.0f;  ///< eye units: a sphere light, sampled; 0: a point
  int samples = 16;     ///< rays per point for a light with a radius
  float bias = 0.002f;  ///< eye units: the shadow ray ignores this much of itself (tnear)
};
struct Globals {
  int maxDepth = 5;
  int samples = 1;  ///< n: n×n stratified samples per pixel
  bool adaptive = false;
  float threshold = 0.05f;
  int adaptiveDepth = 3;
  std::vector<ObjectOptics> optics;  ///< per object
  std::vector<bool> castsShadows;    ///< per object
  std::vector<LightRays> shadows;    ///< per light of the lighting state
  bool scalesAmbient = false;
  bool anyShadows = false;
};
/// The scene's global settings (the defaults where the scene has none).
Globals globalsOf(const Scene& scene);

/// One object of the frame, in eye space.
struct ObjectData {
  const Object* obj = nullptr;
  const Mesh* mesh = nullptr;
  /// Scene::lighting's eye-space lights with this object's materials (as render/ builds it).
  LightingState lighting;
  /// Interpolated shading: the normals and lit colours are per triangle corner (attribute
  /// 3t + k), lit with the triangle's face normal; otherwise per mesh vertex.
  bool perCorner = false;
  bool perVertexLighting = true;  ///< false under Phong: lit per hit
  std::vector<glm::vec3> pEye;    ///< per mesh vertex
  std::vector<glm::vec3> nEye;    ///< per attribute: GL's transformed normal (transformNormal)
  /// The lit colours per attribute (per-vertex shading models only); back ones under two-sided
  /// lighting, secondary ones under separate specular.
  std::vector<glm::vec4> front, back;
  std::vector<glm::vec3> frontSecondary, backSecondary;
  /// Under shadows (Globals::anyShadows), instead of the lit colours: the shares of each
  /// attribute (shadeShares) for the front side and, under two-sided lighting, the back,
  /// plane-major: plane k of attribute a at shares[side][k·attributes + a] (sharePlanes planes).
  std::vector<float> shares[2];
  /// Per attribute and side (with `shares`): bit l set where light l's shares are not all zero
  /// (every bit for lights past 63). A hit whose triangle's attributes have a light's bit clear
  /// gets nothing from that light whatever its visibility: no shadow ray is needed.
  std::vector<std::uint64_t> sharesLit[2];
  bool scalesAmbient = false;
  static std::size_t sharePlanes(std::size_t lights) { return 4 + 6 * lights; }
  std::size_t attributes() const { return nEye.size(); }
  /// Per triangle: (v1 − v0) × (v2 − v0) in eye space, the counter-clockwise normal that says
  /// which side a ray sees.
  std::vector<glm::vec3> faceNormal;
  /// Per triangle, for an object that reflects or refracts (else empty): glm::normalize of
  /// faceNormal, the next wave's normal (trace.cpp's spawn).
  std::vector<glm::vec3> faceUnit;

  std::uint32_t vertex(std::size_t tri, int k) const {
    return mesh->indices[3 * tri + std::size_t(k)];
  }
  std::uint32_t attribute(std::size_t tri, int k) const {
    return perCorner ? std::uint32_t(3 * tri + std::size_t(k)) : vertex(tri, k);
  }
  /// The vertex colour colour material reads (the mesh's, else the object's).
  glm::vec4 color(std::uint32_t v) const {
    return mesh->colors.empty() ? obj->color : mesh->colors[v];
  }
  glm::vec2 st(std::uint32_t v) const {
    return mesh->texcoords.empty() ? glm::vec2(0.0f) : mesh->texcoords[v];
  }
};

/// The camera of the rasterizer as rays (scene/camera_rays.h).
using lightlab::CameraRays;

/// Embree ray masks: every object is seen by the camera's, reflection and refraction rays; the
/// ones that cast shadows by shadow rays too.
inline constexpr unsigned kSeenMask = 1u, kShadowMask = 2u;

/// The Embree device, kept between frames.
class Device {
 public:
  Device();
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  RTCDevice get() const { return device_; }
  /// Throws std::runtime_error with Embree's last error message, if any, naming `what`.
  void check(const char* what);

 private:
  static void onError(void* self, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  std::string error_;
};

/// The frame: the scene's objects prepared and Embree's scene built over them.
class Frame {
 public:
  Frame() = default;
  ~Frame();
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  /// Prepares `scene` (validated by the caller) for tracing.
  void build(Device& device, const Scene& scene);

  const Scene* scene = nullptr;
  CameraRays camera;
  LightingState eyeLights;
  Globals globals;
  std::vector<ObjectData> objects;
  RTCScene rtc = nullptr;
  bool bvhReused = false;  ///< the last build kept the previous frame's Embree scene

 private:
  void release();
  // Whether the Embree scene built from the previous frame's keys fits `scene` (its keys, kept).
  bool keepsBvh(const Scene& scene);
  // What the Embree scene was built from, per object.
  struct Key {
    std::weak_ptr<const Mesh> mesh;
    std::uint64_t hash = 0;  // of its positions and indices
    glm::mat4 viewFromObject{1.0f};
    bool castsShadows = true;
  };
  std::vector<Key> keys_;
};

}  // namespace lightlab::trace::detail
