#include "lightlab/raster/raster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/texture.h"

namespace lightlab::raster {
namespace {

constexpr int kTileSize = 64;
// Guard band: triangles are clipped against |x|, |y| ≤ kGuardBand · w, so window coordinates
// stay within a few viewports of the screen and the 64-bit edge functions cannot overflow.
constexpr float kGuardBand = 4.0f;

// A vertex after the vertex stage, in clip space, carrying everything the fragment stage may
// interpolate. Clipping interpolates it linearly in clip space.
struct ClipVertex {
  glm::vec4 clip;
  glm::vec3 pEye, nEye;
  glm::vec4 color;              // vertex colour (colour material input, for Phong)
  glm::vec4 front, back;        // lit primary colours
  glm::vec3 frontSec, backSec;  // lit secondary colours
  glm::vec2 uv;                 // texture coordinates
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
  auto mix = [t](const auto& u, const auto& v) { return u + (v - u) * t; };
  return {mix(a.clip, b.clip),         mix(a.pEye, b.pEye),       mix(a.nEye, b.nEye),
          mix(a.color, b.color),       mix(a.front, b.front),     mix(a.back, b.back),
          mix(a.frontSec, b.frontSec), mix(a.backSec, b.backSec), mix(a.uv, b.uv)};
}

// Sutherland–Hodgman against one plane d(v) ≥ 0.
template <class Dist>
void clipPolygon(std::vector<ClipVertex>& poly, std::vector<ClipVertex>& scratch, Dist dist) {
  scratch.clear();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const ClipVertex& a = poly[i];
    const ClipVertex& b = poly[(i + 1) % poly.size()];
    const float da = dist(a.clip), db = dist(b.clip);
    if (da >= 0.0f) scratch.push_back(a);
    if ((da >= 0.0f) != (db >= 0.0f)) scratch.push_back(lerp(a, b, da / (da - db)));
  }
  poly.swap(scratch);
}

// A triangle ready to rasterize: fixed-point edges plus what its fragments interpolate.
struct Triangle {
  FixedTriangle fixed;
  ClipVertex v[3];  // in the (counter-clockwise) order of `fixed`
  glm::vec2 xy[3];  // unsnapped window position: attributes interpolate from these, as
                    // llvmpipe's setup does (coverage uses the snapped `fixed`)
  float z[3];       // window depth, linear in screen space
  float invW[3];    // 1/w for perspective correction
  bool backFacing;
  glm::vec4 flatPrimary;  // flat shading: the provoking vertex's colours
  glm::vec3 flatSecondary;
  std::size_t object;
};

std::uint8_t toUnorm8(float c) {
  // Clamp then round to nearest, as GL 2.1 §2.14.9 converts colours to fixed point.
  return static_cast<std::uint8_t>(std::lrint(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

bool depthPasses(DepthFunc f, float z, float stored) {
  switch (f) {
    case DepthFunc::Never:
      return false;
    case DepthFunc::Less:
      return z < stored;
    case DepthFunc::Equal:
      return z == stored;
    case DepthFunc::LessEqual:
      return z <= stored;
    case DepthFunc::Greater:
      return z > stored;
    case DepthFunc::NotEqual:
      return z != stored;
    case DepthFunc::GreaterEqual:
      return z >= stored;
    case DepthFunc::Always:
      return true;
  }
  return true;
}

void validate(const Scene& scene) {
  auto checkSize = [](const char* name, int v) {
    if (v < 1 || v > 16384) {
      throw std::invalid_argument(
          fmt::format("scene {} = {} is invalid: expected [1, 16384]", name, v));
    }
  };
  checkSize("width", scene.width);
  checkSize("height", scene.height);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const Object& obj = scene.objects[o];
    if (!obj.mesh) throw std::invalid_argument(fmt::format("object {}: no mesh", o));
    const Mesh& m = *obj.mesh;
    const std::size_t n = m.positions.size();
    if (m.normals.size() != n) {
      throw std::invalid_argument(
          fmt::format("object {}: {} normals for {} positions (expected one per position)", o,
                      m.normals.size(), n));
    }
    if (!m.colors.empty() && m.colors.size() != n) {
      throw std::invalid_argument(
          fmt::format("object {}: {} colors for {} positions (expected none or one per position)",
                      o, m.colors.size(), n));
    }
    if (!m.texcoords.empty() && m.texcoords.size() != n) {
      throw std::invalid_argument(fmt::format(
          "object {}: {} texcoords for {} positions (expected none or one per position)", o,
          m.texcoords.size(), n));
    }
    if (obj.texture) {
      const Texture& t = *obj.texture;
      if (t.width < 1 || t.height < 1 || t.width > 16384 || t.height > 16384 ||
          t.texels.size() != std::size_t(t.width) * std::size_t(t.height)) {
        throw std::invalid_argument(fmt::format(
            "object {}: texture {}x{} with {} texels is invalid: expected sizes in [1, 16384] "
            "and width*height texels",
            o, t.width, t.height, t.texels.size()));
      }
    }
    if (m.indices.size() % 3 != 0) {
      throw std::invalid_argument(fmt::format(
          "object {}: {} indices is not a multiple of 3 (triangles)", o, m.indices.size()));
    }
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
      if (m.indices[i] >= n) {
        throw std::invalid_argument(fmt::format(
            "object {}: index {} at position {} is out of range [0, {})", o, m.indices[i], i, n));
      }
    }
  }
}

class Renderer {
 public:
  Renderer(const Scene& scene, const RenderOptions& options)
      : scene_(scene),
        width_(scene.width),
        height_(scene.height),
        tilesX_((scene.width + kTileSize - 1) / kTileSize),
        tilesY_((scene.height + kTileSize - 1) / kTileSize),
        threads_(options.threads > 0 ? options.threads
                                     : int(std::max(1u, std::thread::hardware_concurrency()))),
        progress_(options.progress) {}

  Image run(RenderStats* stats) {
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) processObject(o);
    bin();
    color_.assign(std::size_t(width_) * std::size_t(height_), clearColor());
    depth_.assign(color_.size(), std::clamp(scene_.raster.clearDepth, 0.0f, 1.0f));
    rasterizeTiles();
    if (stats != nullptr) {
      stats->trianglesIn = trianglesIn_;
      stats->trianglesDrawn = triangles_.size();
      stats->fragmentsShaded = fragments_.load();
    }
    Image image(width_, height_);
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        image.at(x, height_ - 1 - y) =
            color_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
      }
    }
    return image;
  }

 private:
  glm::u8vec4 clearColor() const {
    const glm::vec4& c = scene_.clearColor;
    return {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
  }

  // Vertex stage for one object, then clipping and setup of its triangles.
  void processObject(std::size_t objectIndex) {
    const Object& obj = scene_.objects[objectIndex];
    const Mesh& mesh = *obj.mesh;
    LightingState& lighting = objectLighting_.emplace_back(scene_.lighting);
    lighting.front = obj.front;
    lighting.back = obj.back;
    lighting.colorMaterial = obj.colorMaterial;

    const float aspect = float(width_) / float(height_);
    const glm::mat4 viewFromObject = scene_.camera.viewFromWorld * obj.worldFromObject;
    const glm::mat4 clipFromView = scene_.camera.clipFromView(aspect);
    const NormalTransform nt =
        makeNormalTransform(viewFromObject, scene_.raster.normalize, scene_.raster.rescaleNormal);
    const bool perVertexLighting =
        scene_.shading == Shading::Flat || scene_.shading == Shading::Gouraud;

    auto makeVertex = [&](std::uint32_t i, const glm::vec3& nObject) {
      ClipVertex v;
      const glm::vec4 pEye = viewFromObject * glm::vec4(mesh.positions[i], 1.0f);
      v.pEye = glm::vec3(pEye);
      v.clip = clipFromView * pEye;
      v.nEye = transformNormal(nt, nObject);
      v.color = mesh.colors.empty() ? obj.color : mesh.colors[i];
      v.uv = mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[i];
      if (scene_.shading != Shading::Phong) {
        const ShadeResult r = shade(lighting, v.pEye, v.nEye, v.color, scene_.variant);
        v.front = r.front.primary;
        v.back = r.back.primary;
        v.frontSec = glm::vec3(r.front.secondary);
        v.backSec = glm::vec3(r.back.secondary);
      }
      return v;
    };

    std::vector<ClipVertex> shared;
    if (perVertexLighting) {
      shared.reserve(mesh.positions.size());
      for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) {
        shared.push_back(makeVertex(i, mesh.normals[i]));
      }
    }
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      ++trianglesIn_;
      const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
      ClipVertex tri[3];
      if (perVertexLighting) {
        tri[0] = shared[i0], tri[1] = shared[i1], tri[2] = shared[i2];
      } else if (scene_.shading == Shading::Interpolated) {
        // The polygon's own normal (lecture: a continuous surface then still looks faceted).
        const glm::vec3 faceNormal = glm::cross(mesh.positions[i1] - mesh.positions[i0],
                                                mesh.positions[i2] - mesh.positions[i0]);
        const float len = glm::length(faceNormal);
        const glm::vec3 n = len > 0.0f ? faceNormal / len : glm::vec3(0.0f);
        tri[0] = makeVertex(i0, n), tri[1] = makeVertex(i1, n), tri[2] = makeVertex(i2, n);
      } else {
        tri[0] = makeVertex(i0, mesh.normals[i0]);
        tri[1] = makeVertex(i1, mesh.normals[i1]);
        tri[2] = makeVertex(i2, mesh.normals[i2]);
      }
      clipAndSetup(tri, objectIndex);
    }
  }

  void clipAndSetup(const ClipVertex (&tri)[3], std::size_t objectIndex) {
    for (const ClipVertex& v : tri) {
      for (int k = 0; k < 4; ++k) {
        if (!std::isfinite(v.clip[k])) return;
      }
    }
    // OpenGL's flat shading takes the last vertex's colour (the provoking vertex); keep both
    // sides' sums, facing is known only after projection.
    const ClipVertex& provoking = tri[2];
    poly_.assign(tri, tri + 3);
    clipPolygon(poly_, scratch_, [](const glm::vec4& c) { return c.z + c.w; });  // near
    clipPolygon(poly_, scratch_, [](const glm::vec4& c) { return c.w - c.z; });  // far
    clipPolygon(poly_, scratch_, [](const glm::vec4& c) { return kGuardBand * c.w - c.x; });
    clipPolygon(poly_, scratch_, [](const glm::vec4& c) { return kGuardBand * c.w + c.x; });
    clipPolygon(poly_, scratch_, [](const glm::vec4& c) { return kGuardBand * c.w - c.y; });
    clipPolygon(poly_, scratch_, [](const glm::vec4& c) { return kGuardBand * c.w + c.y; });
    if (poly_.size() < 3) return;

    // Facing from the whole (clipped) polygon's window-space signed area, as GL 2.1 §2.14.1.
    std::vector<glm::vec3> window(poly_.size());
    for (std::size_t i = 0; i < poly_.size(); ++i) window[i] = toWindow(poly_[i].clip);
    // Clipping keeps well-formed triangles inside the guard band; where float precision was lost
    // (coordinates near 1e30, w near 0) a vertex can still land far outside or be non-finite.
    // Such a triangle is dropped, so the fixed-point setup never overflows.
    const float limit = 2.0f * kGuardBand * float(std::max(width_, height_)) + 16.0f;
    for (const glm::vec3& w : window) {
      if (!(std::abs(w.x) <= limit && std::abs(w.y) <= limit && std::isfinite(w.z))) return;
    }
    float area = 0.0f;
    for (std::size_t i = 0; i < window.size(); ++i) {
      const glm::vec3& a = window[i];
      const glm::vec3& b = window[(i + 1) % window.size()];
      area += a.x * b.y - b.x * a.y;
    }
    const bool ccw = area > 0.0f;
    const bool backFacing = scene_.raster.frontFace == FrontFace::CounterClockwise ? !ccw : ccw;
    const CullMode cull = scene_.raster.cull;
    if (cull == CullMode::FrontAndBack || (cull == CullMode::Back && backFacing) ||
        (cull == CullMode::Front && !backFacing)) {
      return;
    }
    const bool twoSide = scene_.lighting.model.twoSide;
    const bool useBack = backFacing && twoSide;

    for (std::size_t i = 1; i + 1 < poly_.size(); ++i) {
      const std::size_t idx[3] = {0, i, i + 1};
      Triangle t;
      std::int64_t fx[3], fy[3];
      for (int k = 0; k < 3; ++k) {
        fx[k] = toFixed(window[idx[k]].x);
        fy[k] = toFixed(window[idx[k]].y);
      }
      bool flipped = false;
      if (!setupTriangle(fx, fy, t.fixed, flipped)) continue;
      const std::size_t order[3] = {idx[0], flipped ? idx[2] : idx[1], flipped ? idx[1] : idx[2]};
      for (int k = 0; k < 3; ++k) {
        t.v[k] = poly_[order[k]];
        t.xy[k] = glm::vec2(window[order[k]]);
        t.z[k] = window[order[k]].z;
        t.invW[k] = 1.0f / poly_[order[k]].clip.w;
      }
      t.backFacing = useBack;
      t.flatPrimary = useBack ? provoking.back : provoking.front;
      t.flatSecondary = useBack ? provoking.backSec : provoking.frontSec;
      t.object = objectIndex;
      triangles_.push_back(t);
    }
  }

  glm::vec3 toWindow(const glm::vec4& clip) const {
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * float(width_), (ndc.y * 0.5f + 0.5f) * float(height_),
            depthNear_ + (depthFar_ - depthNear_) * (ndc.z * 0.5f + 0.5f)};
  }

  void bin() {
    bins_.assign(std::size_t(tilesX_) * std::size_t(tilesY_), {});
    for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
      const FixedTriangle& f = triangles_[i].fixed;
      const int x0 = std::max(f.minX, 0) / kTileSize, x1 = std::min(f.maxX, width_ - 1) / kTileSize;
      const int y0 = std::max(f.minY, 0) / kTileSize,
                y1 = std::min(f.maxY, height_ - 1) / kTileSize;
      if (f.maxX < 0 || f.maxY < 0 || f.minX >= width_ || f.minY >= height_) continue;
      for (int ty = y0; ty <= y1; ++ty) {
        for (int tx = x0; tx <= x1; ++tx) bins_[std::size_t(ty * tilesX_ + tx)].push_back(i);
      }
    }
  }

  void rasterizeTiles() {
    std::atomic<int> next{0};
    const int tileCount = tilesX_ * tilesY_;
    std::atomic<int> done{0};
    std::mutex progressMutex;
    auto worker = [&] {
      for (int tile; (tile = next.fetch_add(1)) < tileCount;) {
        rasterizeTile(tile);
        const int finished = ++done;
        if (progress_) {
          const std::lock_guard<std::mutex> lock(progressMutex);
          progress_(finished, tileCount);
        }
      }
    };
    const int n = std::min(threads_, tileCount);
    std::vector<std::thread> pool;
    for (int i = 1; i < n; ++i) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  }

  // Every triangle of the tile in submission order: the result cannot depend on threads.
  void rasterizeTile(int tile) {
    const int tx = tile % tilesX_, ty = tile / tilesX_;
    const int x0 = tx * kTileSize, y0 = ty * kTileSize;
    const int x1 = std::min(x0 + kTileSize, width_) - 1, y1 = std::min(y0 + kTileSize, height_) - 1;
    std::size_t fragments = 0;
    for (std::uint32_t i : bins_[std::size_t(tile)]) {
      const Triangle& t = triangles_[i];
      // Barycentric planes from the unsnapped positions: λ_k(x, y) = a_k·x + b_k·y + c_k.
      const glm::vec2* v = t.xy;
      const float area =
          (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
      glm::vec3 plane[3];
      for (int k = 0; k < 3; ++k) {
        const glm::vec2& a = v[(k + 1) % 3];
        const glm::vec2& b = v[(k + 2) % 3];
        plane[k] = glm::vec3(a.y - b.y, b.x - a.x, a.x * b.y - b.x * a.y) / area;
      }
      // Depth interpolates from the snapped positions (the exact edge values), which is what
      // matches Mesa's visibility where surfaces nearly touch.
      const float invArea2 = 1.0f / float(t.fixed.area2);
      forEachCoveredPixel(t.fixed, x0, y0, x1, y1,
                          [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
                            ++fragments;
                            const float z =
                                (float(e0) * t.z[0] + float(e1) * t.z[1] + float(e2) * t.z[2]) *
                                invArea2;
                            const glm::vec3 c(float(x) + 0.5f, float(y) + 0.5f, 1.0f);
                            shadeFragment(t, x, y, z, glm::dot(plane[0], c), glm::dot(plane[1], c),
                                          glm::dot(plane[2], c));
                          });
    }
    fragments_ += fragments;
  }

  void shadeFragment(const Triangle& t, int x, int y, float z, float l0, float l1, float l2) {
    const std::size_t p = std::size_t(y) * std::size_t(width_) + std::size_t(x);
    if (scene_.raster.depthTest && !depthPasses(scene_.raster.depthFunc, z, depth_[p])) return;
    // Perspective-correct weights (GL 2.1 eq. 3.6): barycentrics over w, renormalized.
    float b0 = l0 * t.invW[0], b1 = l1 * t.invW[1], b2 = l2 * t.invW[2];
    const float s = 1.0f / (b0 + b1 + b2);
    b0 *= s, b1 *= s, b2 *= s;
    auto interp = [&](auto member) {
      return t.v[0].*member * b0 + t.v[1].*member * b1 + t.v[2].*member * b2;
    };
    glm::vec4 primary(0.0f);
    glm::vec3 secondary(0.0f);
    switch (scene_.shading) {
      case Shading::Flat:
        primary = t.flatPrimary;
        secondary = t.flatSecondary;
        break;
      case Shading::Interpolated:
      case Shading::Gouraud:
        primary = t.backFacing ? interp(&ClipVertex::back) : interp(&ClipVertex::front);
        secondary = t.backFacing ? interp(&ClipVertex::backSec) : interp(&ClipVertex::frontSec);
        break;
      case Shading::Phong: {
        const glm::vec3 n = interp(&ClipVertex::nEye);
        const float len = glm::length(n);
        const ShadeResult r =
            shade(objectLighting_[t.object], interp(&ClipVertex::pEye), len > 0.0f ? n / len : n,
                  interp(&ClipVertex::color), scene_.variant);
        const SideColors& side = t.backFacing ? r.back : r.front;
        primary = side.primary;
        secondary = glm::vec3(side.secondary);
        break;
      }
    }
    // Texturing combines with the primary colour; the secondary colour is added after it
    // (GL 2.1 §3.9: colour sum), which keeps highlights white over a texture.
    const Object& obj = scene_.objects[t.object];
    if (obj.texture) {
      primary =
          applyTexEnv(obj.texEnv, primary, sampleTexture(*obj.texture, interp(&ClipVertex::uv)));
    }
    const glm::vec4 c = primary + glm::vec4(secondary, 0.0f);
    if (scene_.raster.depthTest) depth_[p] = z;
    color_[p] = {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
  }

  const Scene& scene_;
  int width_, height_, tilesX_, tilesY_, threads_;
  std::function<void(int, int)> progress_;
  // glDepthRange clamps both to [0, 1] (GL 2.1 §2.11.1).
  float depthNear_ = std::clamp(scene_.raster.depthNear, 0.0f, 1.0f);
  float depthFar_ = std::clamp(scene_.raster.depthFar, 0.0f, 1.0f);
  std::vector<LightingState> objectLighting_;
  std::vector<Triangle> triangles_;
  std::vector<std::vector<std::uint32_t>> bins_;
  std::vector<ClipVertex> poly_, scratch_;
  std::vector<glm::u8vec4> color_;
  std::vector<float> depth_;
  std::size_t trianglesIn_ = 0;
  std::atomic<std::size_t> fragments_{0};
};

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
  validate(scene);
  Renderer renderer(scene, options);
  return renderer.run(stats);
}

}  // namespace lightlab::raster
