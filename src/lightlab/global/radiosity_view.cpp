#include "lightlab/global/radiosity_view.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "lightlab/scene/camera_rays.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::global {

HdrImage radiosityImage(const Scene& scene, const RadiositySolution& solution, int width,
                        int height) {
  if (solution.objects.size() != scene.objects.size()) {
    throw std::invalid_argument("radiosityImage: the solution is not of this scene");
  }
  HdrImage out(width, height, glm::vec3(scene.clearColor));
  // Each element vertex's displayed value: its radiosity plus ρ × the ambient term.
  std::vector<std::vector<glm::vec3>> values(scene.objects.size());
  LightingState lit = scene.lighting;
  RTCDevice device = rtcNewDevice(nullptr);
  if (device == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  RTCScene rtc = rtcNewScene(device);
  rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const ObjectRadiosity& r = solution.objects[i];
    if (r.radiosity.size() != r.mesh.positions.size()) {
      rtcReleaseScene(rtc);
      rtcReleaseDevice(device);
      throw std::invalid_argument("radiosityImage: the solution is not of this scene");
    }
    lit.front = o.front;
    lit.colorMaterial = o.colorMaterial;
    const glm::vec3 rho =
        glm::clamp(glm::vec3(effectiveMaterial(lit, Face::Front, o.color).diffuse), 0.0f, 1.0f);
    values[i].resize(r.radiosity.size());
    for (std::size_t v = 0; v < r.radiosity.size(); ++v) {
      values[i][v] = r.radiosity[v] + rho * solution.ambient;
    }
    if (r.mesh.indices.empty()) continue;
    const glm::mat4 eyeFromObject = scene.camera.viewFromWorld * o.worldFromObject;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices =
        static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                    3 * sizeof(float), r.mesh.positions.size()));
    auto* indices = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(std::uint32_t), r.mesh.indices.size() / 3));
    if (vertices == nullptr || indices == nullptr) {
      rtcReleaseGeometry(g);
      rtcReleaseScene(rtc);
      rtcReleaseDevice(device);
      throw std::runtime_error("Embree: rtcSetNewGeometryBuffer failed");
    }
    for (std::size_t v = 0; v < r.mesh.positions.size(); ++v) {
      const glm::vec4 e = eyeFromObject * glm::vec4(r.mesh.positions[v], 1.0f);
      vertices[3 * v] = e.x / e.w;
      vertices[3 * v + 1] = e.y / e.w;
      vertices[3 * v + 2] = e.z / e.w;
    }
    std::copy(r.mesh.indices.begin(), r.mesh.indices.end(), indices);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(rtc, g, unsigned(i));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(rtc);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
    rtcReleaseScene(rtc);
    rtcReleaseDevice(device);
    throw std::runtime_error("Embree: building the radiosity view failed");
  }
  CameraRays camera;
  camera.width = width;
  camera.height = height;
  camera.setProjection(scene.camera.clipFromView(float(width) / float(height)));
  tbb::parallel_for(tbb::blocked_range<int>(0, height, 8),
                    [&](const tbb::blocked_range<int>& rows) {
                      RTCIntersectContext context;
                      rtcInitIntersectContext(&context);
                      for (int y = rows.begin(); y != rows.end(); ++y) {
                        for (int x = 0; x < width; ++x) {
                          glm::vec3 org, dir;
                          camera.ray(double(x) + 0.5, double(height - 1 - y) + 0.5, org, dir);
                          RTCRayHit rh{};
                          rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z;
                          rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
                          rh.ray.tnear = 0.0f;
                          rh.ray.tfar = 1.0f;
                          rh.ray.mask = 1u;
                          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                          rtcIntersect1(rtc, &context, &rh);
                          if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
                          const Mesh& m = solution.objects[rh.hit.geomID].mesh;
                          const std::vector<glm::vec3>& b = values[rh.hit.geomID];
                          const std::uint32_t* t = &m.indices[3 * std::size_t(rh.hit.primID)];
                          const float u = rh.hit.u, v = rh.hit.v;
                          out.at(x, y) = b[t[0]] * (1.0f - u - v) + b[t[1]] * u + b[t[2]] * v;
                        }
                      }
                    });
  rtcReleaseScene(rtc);
  rtcReleaseDevice(device);
  return out;
}

}  // namespace lightlab::global
