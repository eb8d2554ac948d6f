// Internal: the parameter checks behind every geometry function. Each throws
// std::invalid_argument naming the function, the parameter, the rejected value and the valid range,
// e.g. "uvSphere: slices = 2 is invalid: expected [3, 4096]".
// Private to geometry/ (not installed).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "lightlab/geometry/mesh.h"

namespace lightlab::geometry_detail {

/// Largest tessellation count any shape accepts per parameter.
inline constexpr int kMaxDivisions = 4096;

[[noreturn]] inline void fail(std::string_view function, std::string_view parameter,
                              std::string_view value, std::string_view expected) {
  throw std::invalid_argument(
      fmt::format("{}: {} = {} is invalid: expected {}", function, parameter, value, expected));
}

/// Integer in [lo, hi].
inline void requireRange(std::string_view function, std::string_view parameter, int value, int lo,
                         int hi) {
  if (value < lo || value > hi) {
    fail(function, parameter, fmt::format("{}", value), fmt::format("[{}, {}]", lo, hi));
  }
}

/// Finite float in [lo, hi] (rejects NaN).
inline void requireRange(std::string_view function, std::string_view parameter, float value,
                         float lo, float hi) {
  if (!(value >= lo && value <= hi)) {
    fail(function, parameter, fmt::format("{}", value), fmt::format("[{}, {}]", lo, hi));
  }
}

/// Finite float > 0 (rejects NaN and infinity).
inline void requirePositive(std::string_view function, std::string_view parameter, float value) {
  if (!(value > 0.0f) || !std::isfinite(value)) {
    fail(function, parameter, fmt::format("{}", value), "a finite value > 0");
  }
}

/// The index and attribute invariants of Mesh: indices a multiple of 3 and in range, texcoords
/// and colors empty or one per position. Normals are checked only when requireNormals is set.
inline void requireValidMesh(std::string_view function, const Mesh& mesh, bool requireNormals) {
  const std::size_t n = mesh.positions.size();
  if (mesh.indices.size() % 3 != 0) {
    fail(function, "mesh.indices.size()", fmt::format("{}", mesh.indices.size()),
         "a multiple of 3");
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= n) {
      fail(function, fmt::format("mesh.indices[{}]", i), fmt::format("{}", mesh.indices[i]),
           n == 0 ? std::string("no index (the mesh has no positions)")
                  : fmt::format("[0, {}]", n - 1));
    }
  }
  if (requireNormals && mesh.normals.size() != n) {
    fail(function, "mesh.normals.size()", fmt::format("{}", mesh.normals.size()),
         fmt::format("{} (one per position)", n));
  }
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != n) {
    fail(function, "mesh.texcoords.size()", fmt::format("{}", mesh.texcoords.size()),
         fmt::format("0 or {} (one per position)", n));
  }
  if (!mesh.colors.empty() && mesh.colors.size() != n) {
    fail(function, "mesh.colors.size()", fmt::format("{}", mesh.colors.size()),
         fmt::format("0 or {} (one per position)", n));
  }
}

}  // namespace lightlab::geometry_detail
