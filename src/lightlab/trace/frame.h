// What the ray tracer prepares once a frame (frame.cpp) and every tile reads (trace.cpp): each
// object in eye space — its vertices as Embree's triangles (one geometry per object, geomID =
// object index), the per-vertex inputs of the lighting core, the lit vertex colours of the
// per-vertex shading models and each triangle's facing normal — and the camera's rays.
// Internal to trace/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/scene/scene.h"

namespace lightlab::trace::detail {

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
  /// Per triangle: (v1 − v0) × (v2 − v0) in eye space, the counter-clockwise normal that says
  /// which side a ray sees.
  std::vector<glm::vec3> faceNormal;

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

/// The camera of the rasterizer: clipFromView at the viewport's aspect, and its inverse for
/// unprojecting window positions.
struct CameraRays {
  int width = 0, height = 0;
  glm::mat4 clipFromView{1.0f};
  glm::dmat4 viewFromClip{1.0};
  /// The ray through window position (xw, yw) (GL's window coordinates: origin bottom left,
  /// pixel centres at half integers): from the near plane's point (z_ndc = −1) to the far
  /// plane's (z_ndc = +1), so that t ∈ [0, 1] is exactly the view volume's depth range.
  void ray(double xw, double yw, glm::vec3& org, glm::vec3& dir) const;
};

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
  std::vector<ObjectData> objects;
  RTCScene rtc = nullptr;

 private:
  void release();
};

}  // namespace lightlab::trace::detail
