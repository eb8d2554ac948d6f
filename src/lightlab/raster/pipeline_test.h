// Helpers the pipeline's tests share (pipeline_*_test.cpp): vertices at NDC positions, quads,
// pixels, the primary colours and a state covering a framebuffer.
#pragma once

#include <cstddef>

#include <glm/vec4.hpp>

#include "lightlab/raster/pipeline.h"

namespace lightlab::raster::pipeline_test {

// A vertex at NDC (x, y, z) with w = 1, lit colour `c` on both sides.
inline PipelineVertex at(float x, float y, float z, const glm::vec4& c) {
  PipelineVertex v;
  v.clip = {x, y, z, 1.0f};
  v.front = v.back = v.color = c;
  return v;
}

// The NDC square [x0, x1] × [y0, y1] at depth z as two counter-clockwise triangles.
inline void quad(Pipeline& p, float x0, float y0, float x1, float y1, float z, const glm::vec4& c) {
  p.triangle(at(x0, y0, z, c), at(x1, y0, z, c), at(x1, y1, z, c));
  p.triangle(at(x0, y0, z, c), at(x1, y1, z, c), at(x0, y1, z, c));
}

inline glm::u8vec4 pixel(const Framebuffer& fb, int x, int y) {
  return fb.color[std::size_t(y) * std::size_t(fb.width) + std::size_t(x)];
}

inline const glm::vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlue(0, 0, 1, 1);

inline PipelineState stateFor(const Framebuffer& fb) {
  PipelineState s;
  s.viewport = {0, 0, fb.width, fb.height};
  return s;
}

}  // namespace lightlab::raster::pipeline_test
