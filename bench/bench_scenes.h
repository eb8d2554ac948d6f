// The benchmark scenes shared by lightlab-bench (lightlab against Mesa llvmpipe, side by side)
// and lightlab-microbench (Google Benchmark): each is a function that builds a lightlab::Scene
// from a size and a quick flag (small and coarse, for smoke tests). Depth test on, clear colour
// opaque dark grey; lights in eye space.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lightlab/scene/scene.h"

namespace lightlab::bench {

struct SceneOptions {
  /// Image size; 0 = the scene's own (1920×1080, or 320×180 when quick; `default`: its file's).
  int width = 0;
  int height = 0;
  /// Small size and coarse meshes (a 16×8 sphere grid instead of 128×64).
  bool quick = false;
};

/// `vertex`: a 10×10 grid of 128×64 UV spheres (1.6M triangles; back faces culled) filling
/// the screen, 8 coloured lights (2 directional, 3 attenuated point, 3 spot), Gouraud.
Scene vertexScene(const SceneOptions& o);
/// `perpixel`: a big sphere in front of a back wall and a floor covering the screen, 8 lights,
/// Phong. Drawn back to front, so every covered fragment passes the depth test.
Scene perPixelScene(const SceneOptions& o);
/// `flat`: vertexScene with Shading::Flat.
Scene flatScene(const SceneOptions& o);
/// `lights32`: perPixelScene with 32 lights (intensities scaled by 8/32).
Scene lights32Scene(const SceneOptions& o);
/// `overdraw`: 8 full-screen quads (2 triangles each) at depths drawn back to front under
/// GL_LESS, so every layer passes; 8 lights, Gouraud.
Scene overdrawScene(const SceneOptions& o);
/// `fog`: vertexScene under linear fog from 20.8 to 23 eye units toward the clear colour (depth
/// cueing across each sphere, as the Red Book's depthcue.c): every fragment through fog.
Scene fogScene(const SceneOptions& o);
/// `blended`: overdrawScene's layers with alpha 0.5 (their diffuse alpha, which lighting gives
/// the fragments), blended with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA: every layer blends over all
/// those behind it ("blended overdraw").
Scene blendedOverdrawScene(const SceneOptions& o);
/// `default`: lightlab::defaultScene() (scene_json.h) at its own size unless one is given
/// (quick: its own size halved).
Scene defaultBenchScene(const SceneOptions& o);
/// `shadows`: the default scene at 1920×1080 (quick: 480×270; or the size given) with shadow maps
/// (2048² per map, 3×3 PCF) for its three lights — a still view: the maps are drawn once and kept.
Scene shadowsBenchScene(const SceneOptions& o);

/// `raytrace`: defaultBenchScene at 1920×1080 (quick: 320×180) with ray-traced shadows for its
/// three lights, the floor a mirror of reflectance 0.25 (so that bounces happen) and 2 bounces
/// (TraceSettings::maxDepth), 1 sample per pixel.
Scene raytraceScene(const SceneOptions& o);

/// `raytrace640`: the studio's interactive target (issue 26 §4): defaultBenchScene at 640×480
/// (quick: 320×240; or the size given) with ray-traced shadows for its three lights, the floor a
/// mirror of reflectance 0.25 and 1 bounce, 1 sample per pixel.
Scene raytraceStudioScene(const SceneOptions& o);

/// `count` lights in eye space for a scene whose content lies around z = centreZ: cycling
/// directional, point (attenuated) and spot, each coloured, intensities scaled by 8/count.
std::vector<Light> benchLights(std::size_t count, float centreZ);

struct BenchScene {
  std::string name;
  std::string description;
  std::function<Scene(const SceneOptions&)> make;
};

/// The scenes above but `raytrace` and `raytrace640` (their own table), in the order the bench
/// prints them.
const std::vector<BenchScene>& benchScenes();

/// Triangles submitted by a scene (index count / 3 over its objects).
std::size_t triangleCount(const Scene& s);

}  // namespace lightlab::bench
