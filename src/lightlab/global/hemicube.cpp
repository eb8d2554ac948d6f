#include "lightlab/global/hemicube.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "lightlab/raster/pipeline.h"

namespace lightlab::global::detail {

struct Hemicube::Impl {
  // One thread: a hemicube face is small, and a worker pool would spin between its many flushes.
  explicit Impl(int r) : resolution(r), framebuffer(r, r), pipeline(framebuffer, oneThread()) {}
  static raster::PipelineOptions oneThread() {
    raster::PipelineOptions o;
    o.threads = 1;
    return o;
  }
  int resolution;
  raster::Framebuffer framebuffer;
  raster::Pipeline pipeline;
  std::vector<float> top, side;  ///< delta form factors per pixel (side: 0 below the horizon)
  std::vector<glm::vec3> corners;
  std::vector<glm::vec3> normals;  ///< per element, unit (front: counter-clockwise)
  std::vector<raster::PipelineVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<glm::vec4> clip;       ///< this face's clip-space corners
  std::vector<std::uint32_t> drawn;  ///< this face's elements that may cover a pixel
};

namespace {

// The clip planes (|x|, |y|, |z| ≤ w) a clip-space point is outside of, one bit each.
unsigned outside(const glm::vec4& c) {
  return unsigned(c.x > c.w) | unsigned(c.x < -c.w) << 1 | unsigned(c.y > c.w) << 2 |
         unsigned(c.y < -c.w) << 3 | unsigned(c.z > c.w) << 4 | unsigned(c.z < -c.w) << 5;
}

}  // namespace

Hemicube::Hemicube(int resolution) {
  if (resolution < 8 || resolution > 4096 || resolution % 2 != 0) {
    throw std::invalid_argument("radiosity: hemicube = " + std::to_string(resolution) +
                                " is invalid: expected an even number in [8, 4096]");
  }
  impl_ = std::make_unique<Impl>(resolution);
  const int r = resolution;
  impl_->top.resize(std::size_t(r) * std::size_t(r));
  impl_->side.resize(std::size_t(r) * std::size_t(r));
  const double area = (2.0 / r) * (2.0 / r);  // of a pixel, on faces one unit from the centre
  for (int y = 0; y < r; ++y) {
    for (int x = 0; x < r; ++x) {
      const double u = (2.0 * x + 1.0) / r - 1.0, v = (2.0 * y + 1.0) / r - 1.0;
      const double d = u * u + v * v + 1.0;
      const std::size_t i = std::size_t(y) * std::size_t(r) + std::size_t(x);
      // Top face z = 1: cos θ_p = cos θ_q = 1 / √d, r² = d.
      impl_->top[i] = float(area / (std::numbers::pi * d * d));
      // Side face: its image's up (v > 0) is the normal's side; cos θ_p = v / √d.
      impl_->side[i] = v > 0.0 ? float(v * area / (std::numbers::pi * d * d)) : 0.0f;
    }
  }
  raster::PipelineState state;
  state.viewport = {0, 0, r, r};
  state.depthTest = true;
  state.depthFunc = DepthFunc::Less;
  state.shadeMode = raster::ShadeMode::Flat;
  impl_->pipeline.setState(state);
}

Hemicube::~Hemicube() = default;

void Hemicube::setElements(std::span<const glm::vec3> corners) {
  impl_->corners.assign(corners.begin(), corners.end());
  const std::size_t count = corners.size() / 3;
  impl_->normals.resize(count);
  impl_->vertices.resize(3 * count);
  impl_->indices.resize(3 * count);
  impl_->clip.resize(3 * count);
  impl_->drawn.reserve(count);
  for (std::size_t e = 0; e < count; ++e) {
    const glm::vec3 c =
        glm::cross(corners[3 * e + 1] - corners[3 * e], corners[3 * e + 2] - corners[3 * e]);
    const float len = glm::length(c);
    impl_->normals[e] = len > 0.0f ? c / len : glm::vec3(0.0f);
    // The element's number + 1 in 24 bits of colour (0: nothing), exact in RGBA8: k / 255 is
    // stored as k.
    const std::uint32_t id = std::uint32_t(e + 1);
    const glm::vec4 color(float(id & 255u) / 255.0f, float((id >> 8) & 255u) / 255.0f,
                          float((id >> 16) & 255u) / 255.0f, 1.0f);
    for (std::size_t k = 0; k < 3; ++k) {
      impl_->vertices[3 * e + k].front = color;
      impl_->vertices[3 * e + k].back = color;
      impl_->indices[3 * e + k] = std::uint32_t(3 * e + k);
    }
  }
  if (count >= (1u << 24))
    throw std::invalid_argument("radiosity: too many elements for a hemicube");
}

double Hemicube::totalDelta() const {
  double top = 0.0, side = 0.0;
  for (float f : impl_->top) top += double(f);
  for (float f : impl_->side) side += double(f);
  return top + 4.0 * side;
}

void Hemicube::formFactors(const glm::dvec3& centre, const glm::dvec3& n, double nearPlane,
                           double farPlane, std::vector<double>& F) {
  Impl& h = *impl_;
  const std::size_t count = h.normals.size();
  F.assign(count, 0.0);
  // A tangent frame: the faces look along n, ±t and ±b, each with n (or, for the top, b) up.
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 t = glm::normalize(glm::cross(helper, n)), b = glm::cross(n, t);
  const std::array<std::pair<glm::dvec3, glm::dvec3>, 5> faces{
      {{n, b}, {t, n}, {-t, n}, {b, n}, {-b, n}}};
  const glm::dmat4 projection = glm::perspective(std::numbers::pi / 2.0, 1.0, nearPlane, farPlane);
  const int r = h.resolution;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const glm::dmat4 clipFromEye =
        projection * glm::lookAt(centre, centre + faces[f].first, faces[f].second);
    for (std::size_t v = 0; v < h.clip.size(); ++v) {
      h.clip[v] = glm::vec4(clipFromEye * glm::dvec4(glm::dvec3(h.corners[v]), 1.0));
    }
    // Only the elements that may reach this face go to the rasterizer: one whose three corners
    // are outside the same clip plane covers no pixel (clipped whole, or beyond the viewport in
    // the guard band), so leaving it out changes no pixel; most elements are behind one plane.
    h.drawn.clear();
    for (std::uint32_t e = 0; e < count; ++e) {
      if ((outside(h.clip[3 * e]) & outside(h.clip[3 * e + 1]) & outside(h.clip[3 * e + 2])) == 0)
        h.drawn.push_back(e);
    }
    h.pipeline.clearColor(glm::vec4(0.0f));
    h.pipeline.clearDepth(1.0f);
    if (!h.drawn.empty()) {
      // In the elements' order (ties in depth go to the first drawn, as with every element).
      const std::span<raster::PipelineVertex> stored = h.pipeline.vertexStorage(3 * h.drawn.size());
      for (std::size_t j = 0; j < h.drawn.size(); ++j) {
        for (std::size_t k = 0; k < 3; ++k) {
          const std::size_t v = 3 * std::size_t(h.drawn[j]) + k;
          stored[3 * j + k] = h.vertices[v];
          stored[3 * j + k].clip = h.clip[v];
        }
      }
      h.pipeline.drawStored(std::span(h.indices).first(3 * h.drawn.size()));
    }
    h.pipeline.flush();
    const raster::Framebuffer& fb = h.pipeline.framebuffer();
    const std::vector<float>& delta = f == 0 ? h.top : h.side;
    const int firstRow = f == 0 ? 0 : r / 2;  // a side face's lower half is below the horizon
    for (int y = firstRow; y < r; ++y) {
      for (int x = 0; x < r; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(r) + std::size_t(x);
        const glm::u8vec4 c = fb.color[i];
        const std::uint32_t id =
            std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16;
        if (id == 0) continue;
        F[id - 1] += double(delta[i]);
      }
    }
  }
  // Elements seen from behind receive nothing (they only hid what is behind them).
  for (std::size_t e = 0; e < count; ++e) {
    if (F[e] > 0.0 &&
        glm::dot(glm::dvec3(h.normals[e]), centre - glm::dvec3(h.corners[3 * e])) <= 0.0) {
      F[e] = 0.0;
    }
  }
}

}  // namespace lightlab::global::detail
