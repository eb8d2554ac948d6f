// Shadows: how each light's visibility (lighting/shade.h's LightVisibility) is found — not at
// all (the local model of OpenGL and the lecture), from a shadow map drawn by the rasterizer, or
// by shadow rays — and the settings of each way. Plain data, the scene's and every renderer's.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace lightlab {

enum class ShadowMode { Off, Map, Ray };
enum class ShadowFilter { None, Pcf, Pcss };

/// The scene's shadow settings (scene files: "shadows"). The ranges are the readers'.
struct ShadowSettings {
  ShadowMode mode = ShadowMode::Off;
  int mapSize = 2048;      ///< [16, 8192] texels per side (per cascade, per cube face)
  float bias = 0.002f;     ///< [0, 10] world units: the receiver counts as lit this much closer
  float slopeBias = 1.0f;  ///< [0, 100] shadow-map texels, times the receiver's depth slope
  ShadowFilter filter = ShadowFilter::Pcf;
  int pcfSize = 3;             ///< [1, 15] taps per side of the percentage-closer filter
  int cascades = 0;            ///< [0, 4] directional-light cascades; 0: chosen by the view
  bool scalesAmbient = false;  ///< the visibility scales the light's ambient term too
  bool operator==(const ShadowSettings&) const = default;
};

/// One light's shadow settings (scene files: the light's "shadow"); unset values are the
/// scene's.
struct LightShadow {
  std::optional<ShadowMode> mode;
  std::optional<int> mapSize;
  std::optional<float> bias;
  float radius = 0.0f;  ///< [0, 1e6] world units: a sphere light (soft shadows); 0: a point
  int samples = 16;     ///< [1, 1024] shadow rays per point for a light with a radius
  bool operator==(const LightShadow&) const = default;
};

/// Light i's settings: lights[i], or the defaults for a light past its end.
inline LightShadow lightShadow(std::span<const LightShadow> lights, std::size_t i) {
  return i < lights.size() ? lights[i] : LightShadow{};
}
inline ShadowMode shadowMode(const ShadowSettings& s, const LightShadow& l) {
  return l.mode.value_or(s.mode);
}
inline int shadowMapSize(const ShadowSettings& s, const LightShadow& l) {
  return l.mapSize.value_or(s.mapSize);
}
inline float shadowBias(const ShadowSettings& s, const LightShadow& l) {
  return l.bias.value_or(s.bias);
}

}  // namespace lightlab
