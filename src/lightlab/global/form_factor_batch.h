// Form factors from many receiving points to one shooting triangle at once, one SIMD lane per
// receiver (Highway, the widest target the CPU has): Lambert's formula of form_factor.h for the
// receivers that see the whole triangle above their tangent plane, the progressive radiosity
// shot's inner loop (radiosity.cpp). Receivers whose tangent plane cuts the triangle are left to
// pointToPolygonFormFactor, which clips. Private to global/ (not installed).
#pragma once

#include <array>
#include <cstddef>

#include <glm/vec3.hpp>

namespace lightlab::global::detail {

/// The arrays' lengths are `count` rounded up to a multiple of this (the last SIMD vector is read
/// and written whole; its padding lanes' results are meaningless).
inline constexpr std::size_t kFormFactorPadding = 16;

/// Receivers as structure of arrays (eye space): points x, y, z and unit normals nx, ny, nz.
struct ReceiverArrays {
  const double *x, *y, *z, *nx, *ny, *nz;
};

/// For i in [0, count): F[i] = pointToPolygonFormFactor(p_i, n_i, corner) (to rounding) where
/// p_i is in front of the triangle (`front`: its counter-clockwise side's normal, any length)
/// and every corner is on or above p_i's tangent plane; 0 where p_i is behind or in the
/// triangle's plane or every corner is below its tangent plane; −1 where the tangent plane cuts
/// the triangle (the caller's to clip).
void triangleFormFactors(const ReceiverArrays& r, std::size_t count,
                         const std::array<glm::dvec3, 3>& corner, const glm::dvec3& front,
                         double* F);

}  // namespace lightlab::global::detail
