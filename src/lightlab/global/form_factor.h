// Form factors: the fraction of the light leaving a diffuse surface that reaches another, the
// geometry of radiosity (Cohen & Wallace, "Radiosity and Realistic Image Synthesis", ch. 4). In:
// a receiving point with its unit normal and a planar polygon (a shooting element); out: the
// point-to-polygon form factor, exact for an unoccluded polygon (Lambert's formula, the polygon
// first clipped to the point's hemisphere), which progressive radiosity multiplies by the
// polygon's visible fraction (ray casting, radiosity.cpp).
#pragma once

#include <span>

#include <glm/vec3.hpp>

namespace lightlab::global {

/// F(dA → polygon): the form factor from a differential area at p with unit normal n to the
/// planar polygon `vertices` (any winding; at most 8 vertices), radiating from its front side —
/// the side its counter-clockwise winding faces. 0 when p is behind (or in) the polygon's plane
/// or the polygon lies wholly below p's tangent plane; the part below it is clipped away.
/// Lambert (1760): F = (1/2π) Σ_k γ_k · n · (R_k × R_k+1) / |R_k × R_k+1|, R_k = v_k − p, γ_k the
/// angle between R_k and R_k+1.
double pointToPolygonFormFactor(const glm::dvec3& p, const glm::dvec3& n,
                                std::span<const glm::dvec3> vertices);

}  // namespace lightlab::global
