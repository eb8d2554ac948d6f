// Photon mapping (Jensen 1996): the lecture's "photon mapping (with ray tracing for specular
// interactions)". In: a Scene — its objects in eye space on Embree, their materials' diffuse
// reflectance and emission (area lights), their optics (mirror, glass: trace/'s reflectance,
// transmittance, ior, Fresnel), its OpenGL lights (point, spot, directional) as emitters. Two
// maps are traced from the lights (a global map: every diffuse hit; a caustic map: L S+ D paths
// through the objects with optics), kept in kd-trees (nanoflann). Out: a linear picture
// (HdrImage), each pixel the eye ray's radiance in the shared units: direct light by shadow
// rays (exact), caustics from the caustic map, the indirect diffuse by final gathering against
// the global map, mirrors and glass followed as Whitted does (docs/photon-mapping.md).
//
// Units (docs/radiosity.md, "Units"): a value is π × radiance, OpenGL's colour before the clamp.
// A point light of diffuse colour I emits I·spot(ω) per steradian (4π·I in all for a point light;
// its photons' power at their first hit is scaled by d²·att(d), so the irradiance it makes is
// OpenGL's I·att·spot·cos exactly); a directional light makes the irradiance I·spot·cos; an
// emissive material's emission E is its exitance (power E·area, cosine-distributed). A
// Lambertian surface of reflectance ρ under irradiance E shows ρ·E.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "lightlab/image/hdr.h"
#include "lightlab/scene/scene.h"

namespace lightlab::global {

/// The settings are the scene's (Scene::photon, scene/scene.h: the "photon" keys).
using lightlab::PhotonSettings;

struct PhotonStats {
  std::size_t emittedGlobal = 0, emittedCaustic = 0;  ///< photons emitted for each map
  std::size_t storedGlobal = 0, storedCaustic = 0;    ///< photons stored in each map
  std::size_t irradiancePoints = 0;  ///< global photons with a precomputed irradiance
  int passes = 0;             ///< "progressive": the photon passes (emitted/stored: all of them)
  std::size_t hitPoints = 0;  ///< "progressive": the eye pass's hit points
  std::size_t rays = 0;       ///< rays of the eye pass (camera, shadow, gather, specular)
  double traceMilliseconds = 0.0;   ///< photon tracing
  double buildMilliseconds = 0.0;   ///< the kd-trees and the precomputed irradiance
  double renderMilliseconds = 0.0;  ///< the eye pass
};

/// Which photon map an estimate reads.
enum class PhotonMapKind { Global, Caustic };

/// The photon maps of a scene, and the eye pass over them.
class PhotonMapper {
 public:
  /// Traces the photons of `scene` (validated by the caller; its objects and lights in eye
  /// space, as eyeLighting gives them) and builds the maps, on `threads` threads (0: every core).
  /// The result depends on settings.seed alone, not on the threads. Throws
  /// std::invalid_argument for settings out of range (naming the key and its range) and
  /// std::runtime_error when Embree fails. `scene` must outlive the mapper (render reads it).
  PhotonMapper(const Scene& scene, const PhotonSettings& settings, int threads = 0);
  ~PhotonMapper();
  PhotonMapper(const PhotonMapper&) = delete;
  PhotonMapper& operator=(const PhotonMapper&) = delete;

  /// The map's irradiance estimate at pEye with the surface normal nEye (eye space, unit; the
  /// side the light comes from): the k nearest photons within the map's radius, arriving on
  /// that side and stored on a surface facing within about 45° of nEye, under Jensen's cone
  /// filter (k = 1.1). In picture units: a Lambertian surface of reflectance ρ there shows ρ·E.
  glm::vec3 irradiance(PhotonMapKind map, const glm::vec3& pEye, const glm::vec3& nEye) const;

  /// The summed power of the photons emitted for the global map (RGB, the units above): the
  /// lights' power, each light's share split evenly over its photons. With "progressive" the
  /// maps stay empty (irradiance() is 0, photons() none) and this is one pass's, after render().
  glm::dvec3 emittedPower() const;

  /// The photons a map stores, for showing them as points (the studio): each one's eye-space
  /// position and power (RGB, the units above).
  struct StoredPhoton {
    glm::vec3 pEye;
    glm::vec3 power;
  };
  std::vector<StoredPhoton> photons(PhotonMapKind map) const;

  /// The picture: scene.width × scene.height, row 0 at the top, pixel centres. With
  /// settings.method "progressive" the photons are traced here, pass by pass, and afterPass
  /// (when set) gets the picture after each pass (1 to settings.passes), e.g. to watch it
  /// converge; the final gather calls it once, with its picture.
  using PassCallback = std::function<void(int passes, const HdrImage& picture)>;
  HdrImage render(const PassCallback& afterPass = {});

  const PhotonStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// PhotonMapper(scene, scene.photon, threads).render(), its stats in *stats when non-null.
HdrImage renderPhotonMap(const Scene& scene, int threads = 0, PhotonStats* stats = nullptr);

}  // namespace lightlab::global
